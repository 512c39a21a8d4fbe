id: garden-left-tomato-board-3
category: single
tags: [garden-left-tomato-board]
scene: ../scenes/garden.yaml
instruction: move the leftmost tomato onto the board
expect:
- all:
  - ['on', tomato_1, board]
