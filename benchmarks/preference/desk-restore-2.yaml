id: desk-restore-2
category: restore
scene: scenes/desk_messy_4.yaml
memory:
  - scenes/desk_mem_1.yaml
  - scenes/desk_mem_2.yaml
  - scenes/desk_mem_3.yaml
  - scenes/desk_mem_4.yaml
today: 2026-12-21
instruction: put everything back where it was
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
why: 'the laptop sits 4 cm further left than in memory: relations are relative to it, not absolute positions'
tags: [desk, anchor-moved]
