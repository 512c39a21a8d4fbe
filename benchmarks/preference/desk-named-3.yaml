id: desk-named-3
category: like-named
scene: scenes/desk_messy_1.yaml
memory:
  - scenes/desk_mem_1.yaml
  - scenes/desk_mem_2.yaml
  - scenes/desk_mem_3.yaml
  - scenes/desk_mem_4.yaml
today: 2026-12-21
instruction: work mode please
expect:
  - all:
      - ["on", marker, pen_tray]
      - ["on", highlighter, pen_tray]
      - [left_of, pen_tray, laptop]
      - [right_of, mug, laptop]
      - [right_of, notebook, laptop]
      - [in_front_of, notebook, mug]
      - ["on", sticky_notes, notebook]
      - [behind, water_bottle, mug]
tags: [desk, name]
