id: lang3-boardgame-03
scene: scenes/board_game.yaml
instruction: dice go in the box
expect:
- all: [['on', die, box]]
category: plural
tags: [terse, plural]
