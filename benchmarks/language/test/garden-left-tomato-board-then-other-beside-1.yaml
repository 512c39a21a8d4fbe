id: garden-left-tomato-board-then-other-beside-1
category: sequential
tags: [garden-left-tomato-board-then-other-beside]
scene: ../scenes/garden.yaml
instruction: put the left tomato on the board, then put the other one next to it
expect:
- all:
  - ['on', tomato_1, board]
- all:
  - [beside, tomato_2, tomato_1]
