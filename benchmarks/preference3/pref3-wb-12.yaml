id: pref3-wb-12
scene: scenes/wb_now_3.yaml
instruction: put everything back where it was
memory: [scenes/wb_mem_monday.yaml, scenes/wb_mem_saturday.yaml]
today: 2026-12-21
expect:
- all:
  - [in_front_of, pliers, vise]
  - ['on', tape_measure, parts_tray]
  - [in_front_of, utility_knife, parts_tray]
  - [right_of, hammer, utility_knife]
  - ['on', screwdriver, tool_caddy]
may_move: [mug]
why: latest arrangement (clean bench); the mug has no rule and takes the pliers spot
category: restore_all
tags: [spot_taken, no_rule, latest]
