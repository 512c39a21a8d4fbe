id: desk-named-1
category: like-named
scene: scenes/desk_messy_1.yaml
memory:
  - scenes/desk_mem_1.yaml
  - scenes/desk_mem_2.yaml
  - scenes/desk_mem_3.yaml
  - scenes/desk_mem_4.yaml
today: 2026-12-21
instruction: set up my desk for the weekend
expect:
  - all:
      - ["on", marker, pen_tray]
      - ["on", highlighter, pen_tray]
      - [left_of, pen_tray, laptop]
      - [right_of, mug, laptop]
      - ["on", notebook, laptop]
      - ["on", sticky_notes, notebook]
      - [in_front_of, water_bottle, mug]
tags: [desk, name]
