id: pref3-sew-04
scene: scenes/sew_now_1.yaml
instruction: can you make the table look like it did on friday
memory: [scenes/sew_mem_tuesday.yaml, scenes/sew_mem_friday.yaml, scenes/sew_mem_sunday.yaml]
today: 2026-12-21
expect:
- all:
  - ['on', spool, spool_tray]
  - [in_front_of, scissors, sewing_machine]
  - [in_front_of, tape_measure, button_tin]
  - ['on', thimble, button_tin]
category: like_day
tags: [unnamed_memory]
