id: kitchen-unseen-2
category: unseen
scene: scenes/kitchen_messy_2.yaml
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
      - [together, salt, pepper, oil_bottle]
      - [left_of, salt, pepper]
      - [left_of, pepper, oil_bottle]
      - [left_of, oil_bottle, knife_block]
      - [between, salt, kettle, knife_block]
      - [between, pepper, kettle, knife_block]
      - ["on", lime, bowl]
why: the new lime joins the lemons in the bowl; dish soap and sponge go back left of the board
tags: [kitchen_counter, new-object, category]
