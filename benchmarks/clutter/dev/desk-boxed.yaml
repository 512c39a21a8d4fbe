id: clutter-desk-boxed
category: make_room
tags: [boxed_in]
scene: ../scenes/desk.yaml
instruction: put the glasses case in front of the coaster
may_move: [phone, stapler]
expect:
  - all: [[in_front_of, case, coaster]]
