id: fresh-under-first
category: order
scene: scenes/toy_corner.yaml
instruction: put the yellow block on the coaster
tags: [fresh, under-first]
expect:
- all:
  - ['on', yellow_block, coaster]
may_move: [white_block]
