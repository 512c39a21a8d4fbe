id: pref3-sew-09
scene: scenes/sew_now_1.yaml
instruction: the blue spool goes back
memory: [scenes/sew_mem_tuesday.yaml, scenes/sew_mem_friday.yaml, scenes/sew_mem_sunday.yaml]
today: 2026-12-21
expect:
- all:
  - ['on', spool_2, spool_tray]
category: restore_some
tags: [color]
