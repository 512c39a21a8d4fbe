id: pref3-hw-02
scene: scenes/hw_now_1.yaml
instruction: tidy up the desk like on friday
memory: [scenes/hw_mem_friday.yaml, scenes/hw_mem_sunday.yaml]
today: 2026-12-21
expect:
- all:
  - ['on', pencil, pencil_case]
  - [right_of, calculator, workbook]
  - [right_of, eraser, pencil_case]
  - [in_front_of, ruler, workbook]
  - [behind, pencil_case, workbook]
why: the workbook was pushed right; relations are kept relative to it
category: like_day
tags: [anchor_moved]
