id: test-cube-in-bowl
category: container
scene: scenes/four_blocks_tray.yaml
instruction: drop the white cube in the bowl
tags: [test, container]
expect:
- all:
  - ['on', white_cube, bowl]
