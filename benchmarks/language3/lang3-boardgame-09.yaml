id: lang3-boardgame-09
scene: scenes/board_game.yaml
instruction: gather the pawns together
expect:
- all: [[together, pawn]]
category: gather
tags: [gather, plural]
