id: desk-pen-tray-7
category: single
tags: [desk-pen-tray]
scene: ../scenes/desk.yaml
instruction: drop my pen into the tray
expect:
- all:
  - ['on', pen, tray]
