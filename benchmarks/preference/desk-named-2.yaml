id: desk-named-2
category: like-named
scene: scenes/desk_messy_4.yaml
memory:
  - scenes/desk_mem_1.yaml
  - scenes/desk_mem_2.yaml
  - scenes/desk_mem_3.yaml
  - scenes/desk_mem_4.yaml
today: 2026-12-21
instruction: make it look like it did on saturday
expect:
  - all:
      - ["on", marker, pen_tray]
      - ["on", highlighter, pen_tray]
      - [left_of, pen_tray, laptop]
      - [right_of, mug, laptop]
      - ["on", notebook, laptop]
      - ["on", sticky_notes, notebook]
      - [in_front_of, water_bottle, mug]
why: saturday = 2026-12-19, the memory named weekend
tags: [desk, weekday, anchor-moved]
