id: desk-pen-tray-2
category: single
tags: [desk-pen-tray]
scene: ../scenes/desk.yaml
instruction: the pen goes on the tray
expect:
- all:
  - ['on', pen, tray]
