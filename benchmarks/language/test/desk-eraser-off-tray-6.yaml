id: desk-eraser-off-tray-6
category: single
tags: [desk-eraser-off-tray]
scene: ../scenes/desk.yaml
instruction: take the pink eraser off the tray
expect:
- all:
  - ['off', eraser, tray]
