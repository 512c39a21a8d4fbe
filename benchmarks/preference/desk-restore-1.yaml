id: desk-restore-1
category: restore
scene: scenes/desk_messy_1.yaml
memory:
  - scenes/desk_mem_1.yaml
  - scenes/desk_mem_2.yaml
  - scenes/desk_mem_3.yaml
  - scenes/desk_mem_4.yaml
today: 2026-12-21
instruction: tidy up the desk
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
why: the weekend memory (notebook on the laptop) is older; the most recent memory has the work layout
tags: [desk, most-recent, older-memory-differs]
