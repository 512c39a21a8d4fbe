id: desk-eraser-off-tray-1
category: single
tags: [desk-eraser-off-tray]
scene: ../scenes/desk.yaml
instruction: take the eraser off the tray
expect:
- all:
  - ['off', eraser, tray]
