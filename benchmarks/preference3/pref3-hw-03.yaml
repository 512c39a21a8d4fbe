id: pref3-hw-03
scene: scenes/hw_now_1.yaml
instruction: set it up like yesterday pls
memory: [scenes/hw_mem_friday.yaml, scenes/hw_mem_sunday.yaml]
today: 2026-12-21
expect:
- all:
  - ['on', pencil, pencil_case]
  - [left_of, calculator, workbook]
  - [behind, ruler, pencil_case]
  - [in_front_of, eraser, workbook]
category: like_day
tags: [yesterday]
