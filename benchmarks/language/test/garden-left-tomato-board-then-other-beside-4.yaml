id: garden-left-tomato-board-then-other-beside-4
category: sequential
tags: [garden-left-tomato-board-then-other-beside]
scene: ../scenes/garden.yaml
instruction: put the left tomato on the cutting board. once that's done, set the other
  one by it
expect:
- all:
  - ['on', tomato_1, board]
- all:
  - [beside, tomato_2, tomato_1]
