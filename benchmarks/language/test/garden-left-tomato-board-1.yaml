id: garden-left-tomato-board-1
category: single
tags: [garden-left-tomato-board]
scene: ../scenes/garden.yaml
instruction: put the left tomato on the cutting board
expect:
- all:
  - ['on', tomato_1, board]
