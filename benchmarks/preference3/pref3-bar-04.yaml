id: pref3-bar-04
scene: scenes/bar_now_1.yaml
instruction: party setup like saturday
memory: [scenes/bar_mem_martini.yaml, scenes/bar_mem_party.yaml]
today: 2026-12-21
expect:
- all:
  - [left_of, lime_bowl, glass_1]
  - [together, glass_1, glass_2, glass_3]
  - ['on', lime, lime_bowl]
  - [in_front_of, jigger, ice_bucket]
  - [in_front_of, bar_spoon, shaker]
category: like_day
tags: [container_moves_with_contents]
