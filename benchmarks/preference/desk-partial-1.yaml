id: desk-partial-1
category: partial
scene: scenes/desk_messy_2.yaml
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
      - ["on", pen, pen_tray]
why: the blue marker is gone today; a new pen goes with the other writing things in the tray; the laptop was pushed right
tags: [desk, missing-object, new-object, anchor-moved]
