id: desk-putaway-1
category: put-away
scene: scenes/desk_messy_1.yaml
memory:
  - scenes/desk_mem_1.yaml
  - scenes/desk_mem_2.yaml
  - scenes/desk_mem_3.yaml
  - scenes/desk_mem_4.yaml
today: 2026-12-21
instruction: put the mug where it belongs
expect:
  - all:
      - [right_of, mug, laptop]
tags: [desk, single-object]
