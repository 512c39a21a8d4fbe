id: desk-putaway-2
category: put-away
scene: scenes/desk_messy_1.yaml
memory:
  - scenes/desk_mem_1.yaml
  - scenes/desk_mem_2.yaml
  - scenes/desk_mem_3.yaml
  - scenes/desk_mem_4.yaml
today: 2026-12-21
instruction: put the markers away
expect:
  - all:
      - ["on", marker, pen_tray]
why: only the two markers move, into the pen tray where it lies now; the highlighter and the tray stay
tags: [desk, label-plural, container-stays]
