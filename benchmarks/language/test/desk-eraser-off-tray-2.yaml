id: desk-eraser-off-tray-2
category: single
tags: [desk-eraser-off-tray]
scene: ../scenes/desk.yaml
instruction: remove the rubber from the tray
expect:
- all:
  - ['off', eraser, tray]
