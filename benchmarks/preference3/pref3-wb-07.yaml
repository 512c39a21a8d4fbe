id: pref3-wb-07
scene: scenes/wb_now_2.yaml
instruction: the green screwdriver goes away with the others
memory: [scenes/wb_mem_monday.yaml, scenes/wb_mem_saturday.yaml]
today: 2026-12-21
expect:
- all:
  - ['on', screwdriver_3, tool_caddy]
category: unseen_instance
