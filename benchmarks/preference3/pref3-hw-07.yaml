id: pref3-hw-07
scene: scenes/hw_now_3.yaml
instruction: set the desk up for homework mode
memory: [scenes/hw_mem_friday.yaml, scenes/hw_mem_sunday.yaml]
today: 2026-12-21
expect:
- all:
  - [right_of, calculator, workbook]
  - [right_of, eraser, pencil_case]
  - [in_front_of, ruler, workbook]
  - ['on', pencil, pencil_case]
may_move: [juice_box]
why: the juice box stands where the calculator went; there is still room right of the workbook
category: like_name
tags: [spot_taken]
