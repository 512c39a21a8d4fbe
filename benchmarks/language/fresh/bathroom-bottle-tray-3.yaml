id: bathroom-bottle-tray-3
category: single
tags: [bathroom-bottle-tray]
scene: ../scenes/bathroom.yaml
instruction: could you pick the bottle up and place it on the tray
expect:
- all:
  - ['on', bottle, tray]
