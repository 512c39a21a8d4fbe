id: pref3-wb-01
scene: scenes/wb_now_1.yaml
instruction: put the screwdrivers away
memory: [scenes/wb_mem_monday.yaml, scenes/wb_mem_saturday.yaml]
today: 2026-12-21
expect:
- all:
  - ['on', screwdriver, tool_caddy]
category: put_away
