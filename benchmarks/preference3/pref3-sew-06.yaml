id: pref3-sew-06
scene: scenes/sew_now_2.yaml
instruction: tidy up like sunday
memory: [scenes/sew_mem_tuesday.yaml, scenes/sew_mem_friday.yaml, scenes/sew_mem_sunday.yaml]
today: 2026-12-21
expect:
- all:
  - ['on', spool, spool_tray]
  - [right_of, scissors, button_tin]
  - [left_of, tape_measure, button_tin]
why: green spool_4 is new and joins the spools; the glasses case has no rule; the pin cushion is missing
category: restore_all
tags: [unseen_instance, no_rule, missing_object]
