id: lang3-boardgame-07
scene: scenes/board_game.yaml
instruction: roll the dice for me
expect: []
expect_refusal: true
why: rolling dice is not a placement
category: refusal
tags: [outside_relations]
