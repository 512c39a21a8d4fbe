id: pref3-bar-14
scene: scenes/bar_now_3.yaml
instruction: martini night
memory: [scenes/bar_mem_martini.yaml, scenes/bar_mem_party.yaml]
today: 2026-12-21
expect:
- all:
  - [right_of, jigger, shaker]
  - [together, glass_1, glass_2, glass_3]
  - [in_front_of, bar_spoon, shaker]
  - ['on', lime, lime_bowl]
  - [right_of, lime_bowl, glass_3]
may_move: [sunglasses]
category: like_name
tags: [spot_taken, no_rule, terse]
