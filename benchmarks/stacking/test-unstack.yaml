id: test-unstack
category: unstack
scene: scenes/stacked_desk.yaml
instruction: unstack the can and the tin
tags: [test, unstack]
expect:
- all:
  - ['off', spice_can, tin]
  - ['off', tin, shoe_box]
