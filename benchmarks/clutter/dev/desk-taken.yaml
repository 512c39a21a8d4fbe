id: clutter-desk-taken
category: make_room
tags: [taken]
scene: ../scenes/desk.yaml
instruction: put the mug on the coaster
may_move: [sticky]
expect:
  - all: [["on", mug, coaster]]
