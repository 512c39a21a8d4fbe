id: bathroom-toothbrush-beside-bottle-1
category: single
tags: [bathroom-toothbrush-beside-bottle]
scene: ../scenes/bathroom.yaml
instruction: lay the toothbrush down next to the bottle
expect:
- all:
  - [beside, toothbrush, bottle]
