id: bathroom-toothbrush-beside-bottle-3
category: single
tags: [bathroom-toothbrush-beside-bottle]
scene: ../scenes/bathroom.yaml
instruction: can you put the blue toothbrush by the bottle
expect:
- all:
  - [beside, toothbrush, bottle]
