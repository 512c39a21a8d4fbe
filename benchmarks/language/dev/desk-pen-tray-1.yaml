id: desk-pen-tray-1
category: single
tags: [desk-pen-tray]
scene: ../scenes/desk.yaml
instruction: pop the pen onto the tray
expect:
- all:
  - ['on', pen, tray]
