id: bathroom-toothbrush-beside-bottle-4
category: single
tags: [bathroom-toothbrush-beside-bottle]
scene: ../scenes/bathroom.yaml
instruction: place the toothbrush alongside the red bottle
expect:
- all:
  - [beside, toothbrush, bottle]
