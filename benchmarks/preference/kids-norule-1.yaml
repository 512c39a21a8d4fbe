id: kids-norule-1
category: no-rule
scene: scenes/kids_messy_3.yaml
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
may_move: []
why: 'the sippy cup is in no memory and like nothing remembered: it stays where it is'
tags: [kids_table, unknown-object]
