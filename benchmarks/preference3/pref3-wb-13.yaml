id: pref3-wb-13
scene: scenes/wb_now_2.yaml
instruction: hey, can you put the tape measure and the knife back like they were on monday?
memory: [scenes/wb_mem_monday.yaml, scenes/wb_mem_saturday.yaml]
today: 2026-12-21
expect:
- all:
  - ['on', tape_measure, parts_tray]
  - [right_of, utility_knife, parts_tray]
category: like_day
tags: [restore_some]
