id: pref3-wb-04
scene: scenes/wb_now_1.yaml
instruction: put the tape measure where it belongs
memory: [scenes/wb_mem_monday.yaml, scenes/wb_mem_saturday.yaml]
today: 2026-12-21
expect:
- all:
  - ['on', tape_measure, parts_tray]
category: where_it_belongs
