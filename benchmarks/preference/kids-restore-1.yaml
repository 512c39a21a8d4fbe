id: kids-restore-1
category: restore
scene: scenes/kids_messy_1.yaml
memory:
  - scenes/kids_mem_1.yaml
  - scenes/kids_mem_2.yaml
  - scenes/kids_mem_3.yaml
today: 2026-12-21
instruction: tidy up the table
expect:
  - all:
      - ["on", car, basket]
      - ["on", ball, basket]
      - [in_front_of, dinosaur, basket]
      - [together, dino_1, dino_2]
      - ["on", block, block_box]
      - [right_of, teddy, lamp]
      - ["on", crayon_box, book]
why: the orange dinosaur was put in the block box; it belongs in front of the basket, the blocks in the box
tags: [kids_table, most-recent, occupied-container]
