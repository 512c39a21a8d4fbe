id: dev-tower2
category: tower
scene: scenes/blocks_and_plate.yaml
instruction: put the blue block on the red block
tags: [dev, tower-2]
expect:
- all:
  - ['on', blue_block, red_block]
