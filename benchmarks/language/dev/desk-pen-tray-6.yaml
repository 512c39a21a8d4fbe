id: desk-pen-tray-6
category: single
tags: [desk-pen-tray]
scene: ../scenes/desk.yaml
instruction: the blue one should end up on the tray
expect:
- all:
  - ['on', pen, tray]
