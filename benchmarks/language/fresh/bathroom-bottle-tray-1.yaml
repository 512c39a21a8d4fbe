id: bathroom-bottle-tray-1
category: single
tags: [bathroom-bottle-tray]
scene: ../scenes/bathroom.yaml
instruction: grab the bottle and drop it onto the tray
expect:
- all:
  - ['on', bottle, tray]
