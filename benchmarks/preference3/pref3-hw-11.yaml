id: pref3-hw-11
scene: scenes/hw_now_1.yaml
instruction: homework mode pls
memory: [scenes/hw_mem_friday.yaml, scenes/hw_mem_sunday.yaml]
today: 2026-12-21
expect:
- all:
  - ['on', pencil, pencil_case]
  - [right_of, calculator, workbook]
  - [right_of, eraser, pencil_case]
  - [in_front_of, ruler, workbook]
  - [behind, pencil_case, workbook]
category: like_name
tags: [anchor_moved, terse]
