id: kitchen-restore-2
category: restore
scene: scenes/kitchen_messy_1.yaml
memory:
  - scenes/kitchen_mem_1.yaml
  - scenes/kitchen_mem_2.yaml
  - scenes/kitchen_mem_3.yaml
today: 2026-12-21
instruction: can you clean up the kitchen counter and put things where they go?
expect:
  - all:
      - [right_of, canister, kettle]
      - ["on", lemon, bowl]
      - [left_of, dish_soap, cutting_board]
      - [in_front_of, sponge, dish_soap]
      - [together, salt, pepper, oil_bottle]
      - [left_of, salt, pepper]
      - [left_of, pepper, oil_bottle]
      - [left_of, oil_bottle, knife_block]
      - [between, salt, kettle, knife_block]
      - [between, pepper, kettle, knife_block]
tags: [kitchen_counter, most-recent, polite]
