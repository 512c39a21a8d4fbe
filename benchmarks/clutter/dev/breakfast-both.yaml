id: clutter-breakfast-both
category: make_room
tags: [boxed_in, taken]
scene: ../scenes/breakfast.yaml
instruction: put the knife on the plate
may_move: [butter, jam, toast]
expect:
  - all: [["on", knife, plate]]
