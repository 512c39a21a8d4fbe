id: pref3-hw-01
scene: scenes/hw_now_1.yaml
instruction: put the pencils back
memory: [scenes/hw_mem_friday.yaml, scenes/hw_mem_sunday.yaml]
today: 2026-12-21
expect:
- all:
  - ['on', pencil, pencil_case]
category: restore_some
