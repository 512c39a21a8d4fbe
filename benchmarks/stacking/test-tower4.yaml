id: test-tower4
category: tower
scene: scenes/four_blocks_tray.yaml
instruction: make a tower of the big cube, the purple cube, the white cube and the
  black cube
tags: [test, tower-4]
expect:
- all:
  - ['on', purple_cube, big_cube]
  - ['on', white_cube, purple_cube]
  - ['on', black_cube, white_cube]
