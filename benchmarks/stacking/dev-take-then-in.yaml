id: dev-take-then-in
category: container
scene: scenes/stacked_kitchen.yaml
instruction: take the cup off the yellow block, then put the sugar box in the bowl
tags: [dev, take-off, container, sequential]
expect:
- all:
  - ['off', cup, yellow_block]
- all:
  - ['on', sugar_box, bowl]
