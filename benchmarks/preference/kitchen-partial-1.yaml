id: kitchen-partial-1
category: partial
scene: scenes/kitchen_messy_4.yaml
memory:
  - scenes/kitchen_mem_1.yaml
  - scenes/kitchen_mem_2.yaml
  - scenes/kitchen_mem_3.yaml
today: 2026-12-21
instruction: tidy up the counter
expect:
  - all:
      - [right_of, canister, kettle]
      - ["on", lemon, bowl]
      - [left_of, dish_soap, cutting_board]
      - [in_front_of, sponge, dish_soap]
      - [together, salt, pepper]
      - [left_of, salt, pepper]
      - [between, salt, kettle, knife_block]
      - [between, pepper, kettle, knife_block]
may_move: []
why: the oil bottle is gone (salt and pepper still stand together, salt left); the honey jar is new and stays
tags: [kitchen_counter, missing-object, unknown-object]
