id: desk-pen-tray-5
category: single
tags: [desk-pen-tray]
scene: ../scenes/desk.yaml
instruction: would you mind putting the blue pen on the tray
expect:
- all:
  - ['on', pen, tray]
