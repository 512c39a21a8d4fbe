id: pref3-bar-11
scene: scenes/bar_now_3.yaml
instruction: spoon and glasses back for martini night
memory: [scenes/bar_mem_martini.yaml, scenes/bar_mem_party.yaml]
today: 2026-12-21
expect:
- all:
  - [in_front_of, bar_spoon, shaker]
  - [together, glass_1, glass_2, glass_3]
category: like_name
tags: [restore_some]
