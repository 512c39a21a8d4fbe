id: test-under-first
category: order
scene: scenes/stacked_desk.yaml
instruction: put the tin on the coaster
tags: [test, under-first]
expect:
- all:
  - ['on', tin, coaster]
may_move: [spice_can]
