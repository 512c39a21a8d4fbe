id: pref3-sew-01
scene: scenes/sew_now_1.yaml
instruction: spools back on the tray please
memory: [scenes/sew_mem_tuesday.yaml, scenes/sew_mem_friday.yaml, scenes/sew_mem_sunday.yaml]
today: 2026-12-21
expect:
- all:
  - ['on', spool, spool_tray]
category: restore_some
