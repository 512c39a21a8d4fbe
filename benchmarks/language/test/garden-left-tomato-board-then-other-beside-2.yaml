id: garden-left-tomato-board-then-other-beside-2
category: sequential
tags: [garden-left-tomato-board-then-other-beside]
scene: ../scenes/garden.yaml
instruction: first the left tomato goes onto the cutting board, then the other tomato
  goes beside it
expect:
- all:
  - ['on', tomato_1, board]
- all:
  - [beside, tomato_2, tomato_1]
