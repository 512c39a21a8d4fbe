id: kids-partial-1
category: partial
scene: scenes/kids_messy_4.yaml
memory:
  - scenes/kids_mem_1.yaml
  - scenes/kids_mem_2.yaml
  - scenes/kids_mem_3.yaml
today: 2026-12-21
instruction: tidy up the table
expect:
  - all:
      - ["on", car, basket]
      - [in_front_of, dinosaur, basket]
      - ["on", block, block_box]
      - [right_of, teddy, lamp]
      - ["on", crayon_box, book]
      - [together, dino_1, dino_3]
why: the ball and the orange dinosaur are gone; the new blue dinosaur joins the green one in front of the basket
tags: [kids_table, missing-object, new-object]
