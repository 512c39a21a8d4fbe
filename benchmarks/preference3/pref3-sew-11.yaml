id: pref3-sew-11
scene: scenes/sew_now_3.yaml
instruction: put everything back like last time
memory: [scenes/sew_mem_tuesday.yaml, scenes/sew_mem_friday.yaml, scenes/sew_mem_sunday.yaml]
today: 2026-12-21
expect:
- all:
  - ['on', spool, spool_tray]
  - [right_of, scissors, button_tin]
may_move: [glasses_case]
why: 'mending (latest): the glasses case (no rule) overlaps the scissors spot right of the tin; scissors can go a little further forward'
category: restore_all
tags: [spot_taken, no_rule]
