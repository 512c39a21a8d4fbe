id: test-lemon-in-mug
category: container
scene: scenes/stacked_desk.yaml
instruction: put the lemon in the mug
tags: [test, container]
expect:
- all:
  - ['on', lemon, mug]
