id: dev-into-bowl
category: container
scene: scenes/stacked_kitchen.yaml
instruction: put the apple in the bowl
tags: [dev, container]
expect:
- all:
  - ['on', apple, bowl]
