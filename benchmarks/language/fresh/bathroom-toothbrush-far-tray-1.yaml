id: bathroom-toothbrush-far-tray-1
category: single
tags: [bathroom-toothbrush-far-tray]
scene: ../scenes/bathroom.yaml
instruction: keep the toothbrush far away from the tray
expect:
- all:
  - [far_from, toothbrush, tray]
