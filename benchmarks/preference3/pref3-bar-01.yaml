id: pref3-bar-01
scene: scenes/bar_now_1.yaml
instruction: glasses back like on the 12th
memory: [scenes/bar_mem_martini.yaml, scenes/bar_mem_party.yaml]
today: 2026-12-21
expect:
- all:
  - [together, glass_1, glass_2, glass_3]
  - [right_of, lime_bowl, glass_3]
category: like_day
tags: [restore_some]
