id: bathroom-small-cup-tray-1
category: single
tags: [bathroom-small-cup-tray]
scene: ../scenes/bathroom.yaml
instruction: put the small cup on the tray
expect:
- all:
  - ['on', cup_1, tray]
