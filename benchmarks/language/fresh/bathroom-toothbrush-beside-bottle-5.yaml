id: bathroom-toothbrush-beside-bottle-5
category: single
tags: [bathroom-toothbrush-beside-bottle]
scene: ../scenes/bathroom.yaml
instruction: put my toothbrush right next to the bottle
expect:
- all:
  - [beside, toothbrush, bottle]
