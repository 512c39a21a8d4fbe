id: garden-left-tomato-board-4
category: single
tags: [garden-left-tomato-board]
scene: ../scenes/garden.yaml
instruction: can you put the left-hand tomato on the board
expect:
- all:
  - ['on', tomato_1, board]
