id: desk-unseen-1
category: unseen
scene: scenes/desk_messy_2.yaml
memory:
  - scenes/desk_mem_1.yaml
  - scenes/desk_mem_2.yaml
  - scenes/desk_mem_3.yaml
  - scenes/desk_mem_4.yaml
today: 2026-12-21
instruction: put the pen away
expect:
  - all:
      - ["on", pen, pen_tray]
why: no pen was ever seen, but markers and the highlighter always went in the pen tray
tags: [desk, new-object, category]
