id: garden-left-tomato-board-5
category: single
tags: [garden-left-tomato-board]
scene: ../scenes/garden.yaml
instruction: the left tomato belongs on the chopping board
expect:
- all:
  - ['on', tomato_1, board]
