id: dev-tower3
category: tower
scene: scenes/blocks_and_plate.yaml
instruction: build a tower of the red block, the green block and the blue block
tags: [dev, tower-3]
expect:
- all:
  - ['on', green_block, red_block]
  - ['on', blue_block, green_block]
