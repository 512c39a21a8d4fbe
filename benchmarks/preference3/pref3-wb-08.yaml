id: pref3-wb-08
scene: scenes/wb_now_1.yaml
instruction: Put the red screwdriver away.
memory: [scenes/wb_mem_monday.yaml, scenes/wb_mem_saturday.yaml]
today: 2026-12-21
expect:
- all:
  - ['on', screwdriver_1, tool_caddy]
category: put_away
tags: [color]
