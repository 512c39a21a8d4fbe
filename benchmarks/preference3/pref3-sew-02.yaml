id: pref3-sew-02
scene: scenes/sew_now_1.yaml
instruction: set up for quilting
memory: [scenes/sew_mem_tuesday.yaml, scenes/sew_mem_friday.yaml, scenes/sew_mem_sunday.yaml]
today: 2026-12-21
expect:
- all:
  - ['on', spool, spool_tray]
  - [in_front_of, scissors, sewing_machine]
  - [left_of, tape_measure, button_tin]
  - ['on', thimble, button_tin]
  - [left_of, pin_cushion, sewing_machine]
  - [in_front_of, seam_ripper, pin_cushion]
category: like_name
