id: kitchen-refuse-2
category: refusal
scene: scenes/kitchen_messy_1.yaml
memory:
  - scenes/kitchen_mem_1.yaml
  - scenes/kitchen_mem_2.yaml
  - scenes/kitchen_mem_3.yaml
today: 2026-12-21
instruction: put it back where it was
expect_refusal: true
expect: []
why: '"it" has no referent: a dozen objects are out of place and nothing says which one is meant'
tags: [kitchen_counter]
