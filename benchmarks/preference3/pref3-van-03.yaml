id: pref3-van-03
scene: scenes/van_now_1.yaml
instruction: make it like saturday
memory: [scenes/van_mem_everyday.yaml, scenes/van_mem_nightout.yaml]
today: 2026-12-21
expect:
- all:
  - ['on', brush, makeup_tray]
  - [in_front_of, compact, makeup_tray]
  - ['on', lipstick, lipstick_holder]
  - [left_of, palette, makeup_tray]
  - [right_of, mascara, makeup_tray]
category: like_day
