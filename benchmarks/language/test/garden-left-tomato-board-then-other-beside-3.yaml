id: garden-left-tomato-board-then-other-beside-3
category: sequential
tags: [garden-left-tomato-board-then-other-beside]
scene: ../scenes/garden.yaml
instruction: place the leftmost tomato on the board and after that put the other tomato
  next to it
expect:
- all:
  - ['on', tomato_1, board]
- all:
  - [beside, tomato_2, tomato_1]
