id: bathroom-small-cup-tray-2
category: single
tags: [bathroom-small-cup-tray]
scene: ../scenes/bathroom.yaml
instruction: the little cup goes onto the tray
expect:
- all:
  - ['on', cup_1, tray]
