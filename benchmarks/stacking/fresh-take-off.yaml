id: fresh-take-off
category: take-off
scene: scenes/toy_corner.yaml
instruction: take the white block off the yellow one
tags: [fresh, take-off]
expect:
- all:
  - ['off', white_block, yellow_block]
