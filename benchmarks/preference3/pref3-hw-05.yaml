id: pref3-hw-05
scene: scenes/hw_now_2.yaml
instruction: tidy up like last time
memory: [scenes/hw_mem_friday.yaml, scenes/hw_mem_sunday.yaml]
today: 2026-12-21
expect:
- all:
  - ['on', pencil, pencil_case]
  - ['on', pen, pencil_case]
  - [left_of, calculator, workbook]
  - [behind, ruler, pencil_case]
why: pen never seen but pencils go in the case; the phone has no rule and stays; the eraser is missing
category: restore_all
tags: [unseen_category, no_rule, missing_object]
