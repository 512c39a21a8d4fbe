id: test-tower2
category: tower
scene: scenes/four_blocks_tray.yaml
instruction: place the black cube on top of the white cube
tags: [test, tower-2]
expect:
- all:
  - ['on', black_cube, white_cube]
