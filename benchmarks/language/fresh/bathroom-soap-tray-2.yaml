id: bathroom-soap-tray-2
category: single
tags: [bathroom-soap-tray]
scene: ../scenes/bathroom.yaml
instruction: the bar of soap belongs on the tray
expect:
- all:
  - ['on', soap, tray]
