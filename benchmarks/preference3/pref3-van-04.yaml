id: pref3-van-04
scene: scenes/van_now_1.yaml
instruction: put the red lipstick back
memory: [scenes/van_mem_everyday.yaml, scenes/van_mem_nightout.yaml]
today: 2026-12-21
expect:
- all:
  - ['on', lipstick_2, lipstick_holder]
category: restore_some
tags: [color]
