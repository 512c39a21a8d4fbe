id: breakfast-refuse-1
category: refusal
scene: scenes/breakfast_messy_4.yaml
memory:
  - scenes/breakfast_mem_1.yaml
  - scenes/breakfast_mem_2.yaml
  - scenes/breakfast_mem_3.yaml
  - scenes/breakfast_mem_4.yaml
today: 2026-12-21
instruction: put the apple back where it goes
expect_refusal: true
expect: []
why: '"the apple" is singular and both apples (red and green) lie outside the fruit bowl: ambiguous, name both'
tags: [breakfast]
