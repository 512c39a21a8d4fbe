id: pref3-van-09
scene: scenes/van_now_1.yaml
instruction: compact and palette back the way they were for night out
memory: [scenes/van_mem_everyday.yaml, scenes/van_mem_nightout.yaml]
today: 2026-12-21
expect:
- all:
  - [left_of, palette, makeup_tray]
  - [in_front_of, compact, makeup_tray]
category: like_name
tags: [restore_some]
