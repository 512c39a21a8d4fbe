id: kids-refuse-1
category: refusal
scene: scenes/kids_messy_1.yaml
memory:
  - scenes/kids_mem_1.yaml
  - scenes/kids_mem_2.yaml
  - scenes/kids_mem_3.yaml
today: 2026-12-21
instruction: make it like on christmas
expect_refusal: true
expect: []
why: 'no memory from any christmas (memories: 2026-12-15, 12-18, 12-20)'
tags: [kids_table]
