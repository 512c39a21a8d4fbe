id: desk-pen-tray-3
category: single
tags: [desk-pen-tray]
scene: ../scenes/desk.yaml
instruction: could you put the biro in the tray please
expect:
- all:
  - ['on', pen, tray]
