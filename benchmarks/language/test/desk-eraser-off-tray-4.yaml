id: desk-eraser-off-tray-4
category: single
tags: [desk-eraser-off-tray]
scene: ../scenes/desk.yaml
instruction: get the eraser out of the tray please
expect:
- all:
  - ['off', eraser, tray]
