id: kids-named-2
category: like-named
scene: scenes/kids_messy_5.yaml
memory:
  - scenes/kids_mem_1.yaml
  - scenes/kids_mem_2.yaml
  - scenes/kids_mem_3.yaml
today: 2026-12-21
instruction: make it like on friday
expect:
  - all:
      - ["on", car, basket]
      - ["on", ball, basket]
      - [in_front_of, dinosaur, basket]
      - [together, dino_1, dino_2]
      - [in_front_of, block_1, block_box]
      - ["on", block_2, block_1]
      - ["on", block_3, block_2]
      - ["on", teddy, book]
      - ["on", crayon_box, book]
why: friday = 2026-12-18, the playdate memory
tags: [kids_table, weekday, tower]
