id: breakfast-refuse-2
category: refusal
scene: scenes/breakfast_messy_1.yaml
memory:
  - scenes/breakfast_mem_1.yaml
  - scenes/breakfast_mem_2.yaml
  - scenes/breakfast_mem_3.yaml
  - scenes/breakfast_mem_4.yaml
today: 2026-12-21
instruction: set it up like it was this morning
expect_refusal: true
expect: []
why: this morning = 2026-12-21; the newest memory of this table is from 2026-12-20
tags: [breakfast]
