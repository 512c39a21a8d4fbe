id: lang3-boardgame-13
scene: scenes/board_game.yaml
instruction: put the pencil next to the score sheet
expect:
- all: [[beside, pencil, score_sheet]]
category: beside
tags: [simple]
