id: kitchen-named-1
category: like-named
scene: scenes/kitchen_messy_1.yaml
memory:
  - scenes/kitchen_mem_1.yaml
  - scenes/kitchen_mem_2.yaml
  - scenes/kitchen_mem_3.yaml
today: 2026-12-21
instruction: set it up like for the dinner party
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
why: 'dinner party: salt, pepper and oil together on the cutting board'
tags: [kitchen_counter, name]
