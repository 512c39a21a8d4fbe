id: bathroom-comb-between-cups-1
category: single
tags: [bathroom-comb-between-cups]
scene: ../scenes/bathroom.yaml
instruction: put the comb between the cups
expect:
- all:
  - [between, comb, cup_1, cup_2]
