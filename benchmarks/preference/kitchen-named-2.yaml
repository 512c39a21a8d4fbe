id: kitchen-named-2
category: like-named
scene: scenes/kitchen_messy_5.yaml
memory:
  - scenes/kitchen_mem_1.yaml
  - scenes/kitchen_mem_2.yaml
  - scenes/kitchen_mem_3.yaml
today: 2026-12-21
instruction: like on the 19th
expect:
  - all:
      - [right_of, canister, kettle]
      - ["on", lemon, bowl]
      - [left_of, dish_soap, cutting_board]
      - [in_front_of, sponge, dish_soap]
      - [together, salt, pepper, oil_bottle]
      - [left_of, salt, pepper]
      - ["on", salt, cutting_board]
      - ["on", pepper, cutting_board]
      - ["on", oil_bottle, cutting_board]
why: the 19th = 2026-12-19, the dinner party memory; the lemon on the board goes back into the bowl
tags: [kitchen_counter, date-word]
