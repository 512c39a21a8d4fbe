id: dev-support-stack
category: support
scene: scenes/blocks_and_plate.yaml
instruction: put the red block on the plate, then put the green block on the red block
tags: [dev, on-support, sequential]
expect:
- all:
  - ['on', red_block, plate]
- all:
  - ['on', green_block, red_block]
