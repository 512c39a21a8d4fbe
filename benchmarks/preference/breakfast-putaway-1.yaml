id: breakfast-putaway-1
category: put-away
scene: scenes/breakfast_messy_1.yaml
memory:
  - scenes/breakfast_mem_1.yaml
  - scenes/breakfast_mem_2.yaml
  - scenes/breakfast_mem_3.yaml
  - scenes/breakfast_mem_4.yaml
today: 2026-12-21
instruction: put the fork where it belongs
expect:
  - all:
      - [left_of, fork, plate]
why: the fork lies on the plate; it belongs left of it
tags: [breakfast, single-object, off-support]
