id: bathroom-toothbrush-far-tray-2
category: single
tags: [bathroom-toothbrush-far-tray]
scene: ../scenes/bathroom.yaml
instruction: move the toothbrush well away from the tray
expect:
- all:
  - [far_from, toothbrush, tray]
