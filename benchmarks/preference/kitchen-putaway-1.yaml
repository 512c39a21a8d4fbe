id: kitchen-putaway-1
category: put-away
scene: scenes/kitchen_messy_1.yaml
memory:
  - scenes/kitchen_mem_1.yaml
  - scenes/kitchen_mem_2.yaml
  - scenes/kitchen_mem_3.yaml
today: 2026-12-21
instruction: put the lemons back
expect:
  - all:
      - ["on", lemon, bowl]
tags: [kitchen_counter, label-plural, off-support]
