id: fresh-tower4
category: tower
scene: scenes/toy_corner.yaml
instruction: build a tower of the yellow block, the orange block, the purple block
  and the white block
tags: [fresh, tower-4, under-first]
expect:
- all:
  - ['on', orange_block, yellow_block]
  - ['on', purple_block, orange_block]
  - ['on', white_block, purple_block]
