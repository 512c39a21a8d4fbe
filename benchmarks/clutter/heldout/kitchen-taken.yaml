id: clutter-kitchen-taken
category: make_room
tags: [taken]
scene: ../scenes/kitchen.yaml
instruction: put the lemon in the small bowl
may_move: [garlic]
expect:
  - all: [["on", lemon, small_bowl]]
