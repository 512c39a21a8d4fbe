id: desk-pen-tray-4
category: single
tags: [desk-pen-tray]
scene: ../scenes/desk.yaml
instruction: I want the pen on the tray, please
expect:
- all:
  - ['on', pen, tray]
