id: bathroom-soap-tray-3
category: single
tags: [bathroom-soap-tray]
scene: ../scenes/bathroom.yaml
instruction: would you mind moving the green soap onto the tray
expect:
- all:
  - ['on', soap, tray]
