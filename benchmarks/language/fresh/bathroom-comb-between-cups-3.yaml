id: bathroom-comb-between-cups-3
category: single
tags: [bathroom-comb-between-cups]
scene: ../scenes/bathroom.yaml
instruction: place the comb between the small cup and the big cup
expect:
- all:
  - [between, comb, cup_1, cup_2]
