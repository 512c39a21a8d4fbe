id: pref3-van-06
scene: scenes/van_now_2.yaml
instruction: where does the lip gloss go?? put it away pls
memory: [scenes/van_mem_everyday.yaml, scenes/van_mem_nightout.yaml]
today: 2026-12-21
expect:
- all:
  - ['on', lip_gloss, lipstick_holder]
category: unseen_category
