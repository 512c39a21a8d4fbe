id: kids-putaway-2
category: put-away
scene: scenes/kids_messy_1.yaml
memory:
  - scenes/kids_mem_1.yaml
  - scenes/kids_mem_2.yaml
  - scenes/kids_mem_3.yaml
today: 2026-12-21
instruction: put the blocks away
expect:
  - all:
      - ["on", block, block_box]
why: one block was tossed into the basket; the dinosaur in the block box leaves enough room and stays
tags: [kids_table, label-plural, wrong-container]
