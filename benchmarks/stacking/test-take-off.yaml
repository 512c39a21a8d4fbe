id: test-take-off
category: take-off
scene: scenes/stacked_desk.yaml
instruction: take the can off the tin
tags: [test, take-off]
expect:
- all:
  - ['off', spice_can, tin]
