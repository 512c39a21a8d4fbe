id: kitchen-refuse-1
category: refusal
scene: scenes/kitchen_messy_1.yaml
memory:
  - scenes/kitchen_mem_1.yaml
  - scenes/kitchen_mem_2.yaml
  - scenes/kitchen_mem_3.yaml
today: 2026-12-21
instruction: make it like baking day
expect_refusal: true
expect: []
why: no memory is named baking day (the only named one is dinner party)
tags: [kitchen_counter]
