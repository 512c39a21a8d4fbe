id: pref3-hw-10
scene: scenes/hw_now_1.yaml
instruction: ruler and calculator back like in drawing mode
memory: [scenes/hw_mem_friday.yaml, scenes/hw_mem_sunday.yaml]
today: 2026-12-21
expect:
- all:
  - [left_of, calculator, workbook]
  - [behind, ruler, pencil_case]
category: like_name
tags: [restore_some]
