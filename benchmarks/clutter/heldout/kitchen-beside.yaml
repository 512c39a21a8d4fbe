id: clutter-kitchen-beside
category: make_room
tags: [taken]
scene: ../scenes/kitchen.yaml
instruction: set the measuring cup next to the pot
may_move: [spice]
expect:
  - all: [[beside, measuring_cup, pot]]
