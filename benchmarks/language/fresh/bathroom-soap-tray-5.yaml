id: bathroom-soap-tray-5
category: single
tags: [bathroom-soap-tray]
scene: ../scenes/bathroom.yaml
instruction: soap on the tray please
expect:
- all:
  - ['on', soap, tray]
