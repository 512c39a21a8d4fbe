id: lang3-boardgame-04
scene: scenes/board_game.yaml
instruction: take the pawn closest to the green one off the board and put it beside the cards
expect:
- all: [['off', pawn_blue, board], [beside, pawn_blue, cards]]
why: blue pawn gap 0.09 to green, yellow 0.18, red far
category: closest
tags: [closest, pronoun]
