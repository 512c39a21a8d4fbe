id: bathroom-small-cup-tray-3
category: single
tags: [bathroom-small-cup-tray]
scene: ../scenes/bathroom.yaml
instruction: could you set the white cup on the tray
expect:
- all:
  - ['on', cup_1, tray]
