id: garden-left-tomato-board-2
category: single
tags: [garden-left-tomato-board]
scene: ../scenes/garden.yaml
instruction: the tomato on the left goes on the board
expect:
- all:
  - ['on', tomato_1, board]
