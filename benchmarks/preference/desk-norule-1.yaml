id: desk-norule-1
category: no-rule
scene: scenes/desk_messy_3.yaml
memory:
  - scenes/desk_mem_1.yaml
  - scenes/desk_mem_2.yaml
  - scenes/desk_mem_3.yaml
  - scenes/desk_mem_4.yaml
today: 2026-12-21
instruction: clean up the desk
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
may_move: []
why: 'the stapler never appears in any memory and nothing like it does: it has no place, so it stays where it is while the rest is tidied'
tags: [desk, unknown-object]
