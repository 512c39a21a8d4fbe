id: lang3-boardgame-08
scene: scenes/board_game.yaml
instruction: could u put the hourglass behind the bowl
expect:
- all: [[behind, hourglass, bowl]]
category: position
tags: [typo]
