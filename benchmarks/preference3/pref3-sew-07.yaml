id: pref3-sew-07
scene: scenes/sew_now_2.yaml
instruction: put the new green thread away with the others
memory: [scenes/sew_mem_tuesday.yaml, scenes/sew_mem_friday.yaml, scenes/sew_mem_sunday.yaml]
today: 2026-12-21
expect:
- all:
  - ['on', spool_4, spool_tray]
category: unseen_instance
