id: pref3-van-01
scene: scenes/van_now_1.yaml
instruction: put my brushes away
memory: [scenes/van_mem_everyday.yaml, scenes/van_mem_nightout.yaml]
today: 2026-12-21
expect:
- all:
  - ['on', brush, makeup_tray]
category: put_away
