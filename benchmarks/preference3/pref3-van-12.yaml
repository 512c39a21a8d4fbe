id: pref3-van-12
scene: scenes/van_now_1.yaml
instruction: brown brush back in the tray, then the black one
memory: [scenes/van_mem_everyday.yaml, scenes/van_mem_nightout.yaml]
today: 2026-12-21
expect:
- all:
  - ['on', brush_2, makeup_tray]
- all:
  - ['on', brush_1, makeup_tray]
category: restore_some
tags: [color, sequential]
