id: lang3-boardgame-05
scene: scenes/board_game.yaml
instruction: put the leftmost pawn on top of the card deck
expect:
- all: [['on', pawn_red, cards]]
why: red pawn x=-0.25, yellow -0.20
category: position
tags: [leftmost, synonym]
