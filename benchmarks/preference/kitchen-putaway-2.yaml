id: kitchen-putaway-2
category: put-away
scene: scenes/kitchen_messy_1.yaml
memory:
  - scenes/kitchen_mem_1.yaml
  - scenes/kitchen_mem_2.yaml
  - scenes/kitchen_mem_3.yaml
today: 2026-12-21
instruction: put the salt and pepper back where they belong
expect:
  - all:
      - [together, salt, pepper]
      - [left_of, salt, pepper]
      - [between, salt, kettle, knife_block]
      - [between, pepper, kettle, knife_block]
why: salt and pepper stand together, salt on the left, along the back between kettle and knife block; the oil bottle is not asked for and stays
tags: [kitchen_counter, two-objects, off-support]
