id: clutter-kitchen-both
category: make_room
tags: [boxed_in, taken]
scene: ../scenes/kitchen.yaml
instruction: move the tomato into the small bowl
may_move: [grater, garlic]
expect:
  - all: [["on", tomato, small_bowl]]
