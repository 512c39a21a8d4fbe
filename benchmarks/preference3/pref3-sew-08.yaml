id: pref3-sew-08
scene: scenes/sew_now_3.yaml
instruction: scissors back where they were on friday
memory: [scenes/sew_mem_tuesday.yaml, scenes/sew_mem_friday.yaml, scenes/sew_mem_sunday.yaml]
today: 2026-12-21
expect:
- all:
  - [in_front_of, scissors, sewing_machine]
may_move: [glasses_case]
why: the glasses case lies where the scissors went; there is still room in front of the machine
category: like_day
tags: [spot_taken, restore_some]
