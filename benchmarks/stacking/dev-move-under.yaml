id: dev-move-under
category: order
scene: scenes/stacked_kitchen.yaml
instruction: put the yellow block on the plate
tags: [dev, under-first]
expect:
- all:
  - ['on', yellow_block, plate]
may_move: [cup]
