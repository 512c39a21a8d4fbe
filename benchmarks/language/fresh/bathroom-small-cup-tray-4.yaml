id: bathroom-small-cup-tray-4
category: single
tags: [bathroom-small-cup-tray]
scene: ../scenes/bathroom.yaml
instruction: move the smaller cup to the tray
expect:
- all:
  - ['on', cup_1, tray]
