id: garden-left-tomato-board-6
category: single
tags: [garden-left-tomato-board]
scene: ../scenes/garden.yaml
instruction: place the left tomato on top of the board
expect:
- all:
  - ['on', tomato_1, board]
