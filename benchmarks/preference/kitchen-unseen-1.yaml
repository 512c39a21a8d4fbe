id: kitchen-unseen-1
category: unseen
scene: scenes/kitchen_messy_2.yaml
memory:
  - scenes/kitchen_mem_1.yaml
  - scenes/kitchen_mem_2.yaml
  - scenes/kitchen_mem_3.yaml
today: 2026-12-21
instruction: put the lime away
expect:
  - all:
      - ["on", lime, bowl]
why: no lime was ever seen; citrus (the lemons) always goes in the bowl
tags: [kitchen_counter, new-object, category]
