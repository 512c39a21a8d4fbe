id: dev-on-top
category: tower
scene: scenes/blocks_and_plate.yaml
instruction: stack the green block on top of the red block
tags: [dev, tower-2]
expect:
- all:
  - ['on', green_block, red_block]
