id: coffee-refuse-1
category: refusal
scene: scenes/coffee_messy_1.yaml
memory:
  - scenes/coffee_mem_1.yaml
  - scenes/coffee_mem_2.yaml
  - scenes/coffee_mem_3.yaml
today: 2026-12-21
instruction: like the day before yesterday
expect_refusal: true
expect: []
why: the day before yesterday = 2026-12-19; the memories are from 12-13, 12-18 and 12-20
tags: [coffee_table]
