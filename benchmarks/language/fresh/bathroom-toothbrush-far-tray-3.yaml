id: bathroom-toothbrush-far-tray-3
category: single
tags: [bathroom-toothbrush-far-tray]
scene: ../scenes/bathroom.yaml
instruction: the toothbrush should be far from the tray
expect:
- all:
  - [far_from, toothbrush, tray]
