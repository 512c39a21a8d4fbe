id: clutter-desk-taken-eraser
category: make_room
tags: [taken]
scene: ../scenes/desk.yaml
instruction: put the eraser on the coaster
may_move: [sticky]
expect:
  - all: [["on", eraser, coaster]]
