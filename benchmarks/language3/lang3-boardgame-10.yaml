id: lang3-boardgame-10
scene: scenes/board_game.yaml
instruction: put the white die in the box, then put the red one next to it
expect:
- all: [['on', die_1, box]]
- all: [[beside, die_2, die_1], ['on', die_1, box]]
category: sequence
tags: [sequence, pronoun, other_one]
