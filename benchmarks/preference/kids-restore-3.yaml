id: kids-restore-3
category: restore
scene: scenes/kids_messy_5.yaml
memory:
  - scenes/kids_mem_1.yaml
  - scenes/kids_mem_2.yaml
  - scenes/kids_mem_3.yaml
today: 2026-12-21
instruction: clean up the toys please
expect:
  - all:
      - ["on", car, basket]
      - ["on", ball, basket]
      - [in_front_of, dinosaur, basket]
      - [together, dino_1, dino_2]
      - ["on", block, block_box]
      - [right_of, teddy, lamp]
why: 'cars are in the block box and blocks in the basket: they must swap; the crayons are already on the book'
tags: [kids_table, swapped-containers]
