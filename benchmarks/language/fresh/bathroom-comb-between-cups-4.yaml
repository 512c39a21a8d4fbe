id: bathroom-comb-between-cups-4
category: single
tags: [bathroom-comb-between-cups]
scene: ../scenes/bathroom.yaml
instruction: move the black comb between both cups
expect:
- all:
  - [between, comb, cup_1, cup_2]
