id: pref3-van-11
scene: scenes/van_now_3.yaml
instruction: palette and compact like on the 11th please
memory: [scenes/van_mem_everyday.yaml, scenes/van_mem_nightout.yaml]
today: 2026-12-21
expect:
- all:
  - [in_front_of, palette, makeup_tray]
  - ['on', compact, makeup_tray]
may_move: [glass]
why: a glass of water stands on the palette spot in front of the tray; moving the glass aside (or a nearby free spot) is fine
category: like_day
tags: [spot_taken, no_rule]
