id: dev-take-off
category: take-off
scene: scenes/stacked_kitchen.yaml
instruction: take the cup off the yellow block
tags: [dev, take-off]
expect:
- all:
  - ['off', cup, yellow_block]
