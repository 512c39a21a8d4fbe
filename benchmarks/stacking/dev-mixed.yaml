id: dev-mixed
category: mixed
scene: scenes/blocks_and_plate.yaml
instruction: put the red block to the left of the plate, then put the blue block on
  the red block
tags: [dev, 2d, sequential]
expect:
- all:
  - [left_of, red_block, plate]
- all:
  - ['on', blue_block, red_block]
