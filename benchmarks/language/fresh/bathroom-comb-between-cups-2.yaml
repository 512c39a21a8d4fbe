id: bathroom-comb-between-cups-2
category: single
tags: [bathroom-comb-between-cups]
scene: ../scenes/bathroom.yaml
instruction: the comb goes in between the two cups
expect:
- all:
  - [between, comb, cup_1, cup_2]
