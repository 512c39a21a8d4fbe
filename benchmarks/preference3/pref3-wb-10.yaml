id: pref3-wb-10
scene: scenes/wb_now_1.yaml
instruction: knife and hammer back like on saturday
memory: [scenes/wb_mem_monday.yaml, scenes/wb_mem_saturday.yaml]
today: 2026-12-21
expect:
- all:
  - [in_front_of, utility_knife, parts_tray]
  - [right_of, hammer, utility_knife]
category: like_day
tags: [restore_some]
