id: pref3-van-05
scene: scenes/van_now_2.yaml
instruction: tidy up like last time
memory: [scenes/van_mem_everyday.yaml, scenes/van_mem_nightout.yaml]
today: 2026-12-21
expect:
- all:
  - ['on', brush, makeup_tray]
  - ['on', lipstick, lipstick_holder]
  - ['on', lip_gloss, lipstick_holder]
  - [left_of, palette, makeup_tray]
  - [in_front_of, compact, makeup_tray]
  - [right_of, mascara, makeup_tray]
why: lip gloss never seen but lipsticks go in the holder; the hair clip has no rule; the perfume is missing
category: restore_all
tags: [unseen_category, no_rule, missing_object]
