id: kids-restore-2
category: restore
scene: scenes/kids_messy_1.yaml
memory:
  - scenes/kids_mem_1.yaml
  - scenes/kids_mem_2.yaml
  - scenes/kids_mem_3.yaml
today: 2026-12-21
instruction: put everything back where it was
expect:
  - all:
      - ["on", car, basket]
      - ["on", ball, basket]
      - [in_front_of, dinosaur, basket]
      - [together, dino_1, dino_2]
      - ["on", block, block_box]
      - [right_of, teddy, lamp]
      - ["on", crayon_box, book]
why: the playdate memory (tower of blocks, teddy on the book) is older than the tidy one of 2026-12-20
tags: [kids_table, most-recent]
