id: pref3-wb-11
scene: scenes/wb_now_3.yaml
instruction: pliers go back where they live
memory: [scenes/wb_mem_monday.yaml, scenes/wb_mem_saturday.yaml]
today: 2026-12-21
expect:
- all:
  - [in_front_of, pliers, vise]
may_move: [mug]
why: a mug stands on the pliers spot in front of the vise; there is room beside it
category: where_it_belongs
tags: [spot_taken]
