id: lang3-boardgame-01
scene: scenes/board_game.yaml
instruction: put the red pawn in the box
expect:
- all: [['on', pawn_red, box]]
category: attribute
tags: [color]
