id: garden-left-tomato-board-then-other-beside-5
category: sequential
tags: [garden-left-tomato-board-then-other-beside]
scene: ../scenes/garden.yaml
instruction: put the left tomato on the board and then the other one beside it
expect:
- all:
  - ['on', tomato_1, board]
- all:
  - [beside, tomato_2, tomato_1]
