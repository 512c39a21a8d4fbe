id: test-tower3-tray
category: support
scene: scenes/four_blocks_tray.yaml
instruction: put the purple cube on the tray, then stack the white cube on the purple
  cube
tags: [test, on-support, sequential]
expect:
- all:
  - ['on', purple_cube, tray]
- all:
  - ['on', white_cube, purple_cube]
