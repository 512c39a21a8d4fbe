id: dev-top-to-tray
category: take-off
scene: scenes/tower_of_three.yaml
instruction: put the blue block on the tray
tags: [dev, take-off, on-support]
expect:
- all:
  - ['on', blue_block, tray]
