id: desk-eraser-off-tray-3
category: single
tags: [desk-eraser-off-tray]
scene: ../scenes/desk.yaml
instruction: could you lift the eraser off of the tray
expect:
- all:
  - ['off', eraser, tray]
