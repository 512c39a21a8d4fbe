id: lang3-boardgame-06
scene: scenes/board_game.yaml
instruction: put the board in the box
expect: []
expect_refusal: true
why: the 40 cm board cannot be gripped (too wide, 1 cm) and does not fit the 30x20 cm box
category: refusal
tags: [impossible]
