id: kids-putaway-1
category: put-away
scene: scenes/kids_messy_1.yaml
memory:
  - scenes/kids_mem_1.yaml
  - scenes/kids_mem_2.yaml
  - scenes/kids_mem_3.yaml
today: 2026-12-21
instruction: put the cars away
expect:
  - all:
      - ["on", car, basket]
why: one car lies on the book, one on the table; both go in the basket
tags: [kids_table, label-plural]
