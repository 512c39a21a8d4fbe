id: dev-unstack
category: unstack
scene: scenes/tower_of_three.yaml
instruction: unstack the blocks
tags: [dev, unstack]
expect:
- all:
  - ['off', blue_block, green_block]
  - ['off', green_block, red_block]
