id: pref3-sew-10
scene: scenes/sew_now_1.yaml
instruction: thimble where it belongs
memory: [scenes/sew_mem_tuesday.yaml, scenes/sew_mem_friday.yaml, scenes/sew_mem_sunday.yaml]
today: 2026-12-21
expect:
- all:
  - ['on', thimble, button_tin]
category: where_it_belongs
