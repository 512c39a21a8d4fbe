id: bathroom-bottle-tray-2
category: single
tags: [bathroom-bottle-tray]
scene: ../scenes/bathroom.yaml
instruction: take the shampoo bottle and set it down on the tray
expect:
- all:
  - ['on', bottle, tray]
