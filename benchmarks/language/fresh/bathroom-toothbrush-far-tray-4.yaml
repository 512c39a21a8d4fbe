id: bathroom-toothbrush-far-tray-4
category: single
tags: [bathroom-toothbrush-far-tray]
scene: ../scenes/bathroom.yaml
instruction: put the blue toothbrush a long way from the tray
expect:
- all:
  - [far_from, toothbrush, tray]
