id: pref3-van-10
scene: scenes/van_now_1.yaml
instruction: the mascara goes back where it belongs
memory: [scenes/van_mem_everyday.yaml, scenes/van_mem_nightout.yaml]
today: 2026-12-21
expect:
- all:
  - [right_of, mascara, makeup_tray]
category: where_it_belongs
