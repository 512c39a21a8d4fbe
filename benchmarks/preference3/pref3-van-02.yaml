id: pref3-van-02
scene: scenes/van_now_1.yaml
instruction: everyday look setup please
memory: [scenes/van_mem_everyday.yaml, scenes/van_mem_nightout.yaml]
today: 2026-12-21
expect:
- all:
  - ['on', brush, makeup_tray]
  - ['on', compact, makeup_tray]
  - ['on', lipstick, lipstick_holder]
  - [in_front_of, palette, makeup_tray]
  - [right_of, mascara, makeup_tray]
category: like_name
