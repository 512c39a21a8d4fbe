id: pref3-sew-03
scene: scenes/sew_now_1.yaml
instruction: mending setup, thanks!
memory: [scenes/sew_mem_tuesday.yaml, scenes/sew_mem_friday.yaml, scenes/sew_mem_sunday.yaml]
today: 2026-12-21
expect:
- all:
  - ['on', spool, spool_tray]
  - [right_of, scissors, button_tin]
  - [left_of, tape_measure, button_tin]
  - ['on', thimble, button_tin]
category: like_name
