id: bathroom-bottle-tray-5
category: single
tags: [bathroom-bottle-tray]
scene: ../scenes/bathroom.yaml
instruction: the bottle should end up on the tray
expect:
- all:
  - ['on', bottle, tray]
