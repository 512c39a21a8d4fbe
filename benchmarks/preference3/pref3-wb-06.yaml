id: pref3-wb-06
scene: scenes/wb_now_2.yaml
instruction: tidy the bench like last time
memory: [scenes/wb_mem_monday.yaml, scenes/wb_mem_saturday.yaml]
today: 2026-12-21
expect:
- all:
  - ['on', screwdriver, tool_caddy]
  - [in_front_of, pliers, vise]
  - ['on', tape_measure, parts_tray]
  - [in_front_of, utility_knife, parts_tray]
why: a third (green) screwdriver joins the others; the wood glue has no rule and stays; the hammer is missing
category: restore_all
tags: [unseen_instance, no_rule, missing_object]
