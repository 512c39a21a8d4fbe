id: clutter-kitchen-boxed
category: make_room
tags: [boxed_in]
scene: ../scenes/kitchen.yaml
instruction: place the peeler in front of the onion
may_move: [spice]
expect:
  - all: [[in_front_of, peeler, onion]]
