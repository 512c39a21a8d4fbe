id: bathroom-toothbrush-beside-bottle-2
category: single
tags: [bathroom-toothbrush-beside-bottle]
scene: ../scenes/bathroom.yaml
instruction: the toothbrush should sit beside the bottle
expect:
- all:
  - [beside, toothbrush, bottle]
