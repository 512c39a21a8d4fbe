id: lang3-boardgame-12
scene: scenes/board_game.yaml
instruction: pack the cards and both dice into the box but leave the pawns where they are
expect:
- all: [['on', cards, box], ['on', die, box]]
category: negation
tags: [negation]
