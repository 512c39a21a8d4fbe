id: lang3-boardgame-11
scene: scenes/board_game.yaml
instruction: swap the blue and green pawns
expect:
- all: [[right_of, pawn_blue, pawn_green], ['on', pawn_blue, board], ['on', pawn_green, board]]
why: blue starts left-front of green; swapped it is to green's right (35 deg off +x)
category: swap
tags: [swap]
