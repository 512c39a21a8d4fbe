id: bathroom-bottle-tray-4
category: single
tags: [bathroom-bottle-tray]
scene: ../scenes/bathroom.yaml
instruction: lift the red bottle and put it on the tray
expect:
- all:
  - ['on', bottle, tray]
