id: pref3-wb-03
scene: scenes/wb_now_1.yaml
instruction: clean bench, please
memory: [scenes/wb_mem_monday.yaml, scenes/wb_mem_saturday.yaml]
today: 2026-12-21
expect:
- all:
  - ['on', screwdriver, tool_caddy]
  - [in_front_of, pliers, vise]
  - ['on', tape_measure, parts_tray]
  - ['on', bits_box, parts_tray]
  - [in_front_of, utility_knife, parts_tray]
  - [right_of, hammer, utility_knife]
category: like_name
