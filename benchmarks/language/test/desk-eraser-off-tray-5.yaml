id: desk-eraser-off-tray-5
category: single
tags: [desk-eraser-off-tray]
scene: ../scenes/desk.yaml
instruction: the eraser should come off the tray
expect:
- all:
  - ['off', eraser, tray]
