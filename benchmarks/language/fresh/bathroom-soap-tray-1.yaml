id: bathroom-soap-tray-1
category: single
tags: [bathroom-soap-tray]
scene: ../scenes/bathroom.yaml
instruction: pop the soap onto the tray
expect:
- all:
  - ['on', soap, tray]
