id: kids-unseen-1
category: unseen
scene: scenes/kids_messy_2.yaml
memory:
  - scenes/kids_mem_1.yaml
  - scenes/kids_mem_2.yaml
  - scenes/kids_mem_3.yaml
today: 2026-12-21
instruction: put the blue car away
expect:
  - all:
      - ["on", car_3, basket]
why: the blue car was never seen; cars always went in the basket
tags: [kids_table, new-object]
