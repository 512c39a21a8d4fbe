id: bathroom-small-cup-tray-5
category: single
tags: [bathroom-small-cup-tray]
scene: ../scenes/bathroom.yaml
instruction: place the tiny cup on top of the tray
expect:
- all:
  - ['on', cup_1, tray]
