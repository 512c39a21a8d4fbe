id: lang3-boardgame-02
scene: scenes/board_game.yaml
instruction: game's over, put all the pawns back in the box
expect:
- all: [['on', pawn, box]]
category: plural
tags: [plural, chatty]
