id: bathroom-soap-tray-4
category: single
tags: [bathroom-soap-tray]
scene: ../scenes/bathroom.yaml
instruction: I want the soap on the tray
expect:
- all:
  - ['on', soap, tray]
