id: clutter-breakfast-boxed
category: make_room
tags: [boxed_in]
scene: ../scenes/breakfast.yaml
instruction: put the spoon in front of the orange
may_move: [salt]
expect:
  - all: [[in_front_of, spoon, orange]]
