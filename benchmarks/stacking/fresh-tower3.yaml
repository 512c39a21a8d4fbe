id: fresh-tower3
category: tower
scene: scenes/toy_corner.yaml
instruction: make a tower of the orange block, the purple block and the white block
tags: [fresh, tower-3]
expect:
- all:
  - ['on', purple_block, orange_block]
  - ['on', white_block, purple_block]
