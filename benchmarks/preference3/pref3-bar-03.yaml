id: pref3-bar-03
scene: scenes/bar_now_1.yaml
instruction: set up for martini night
memory: [scenes/bar_mem_martini.yaml, scenes/bar_mem_party.yaml]
today: 2026-12-21
expect:
- all:
  - [together, glass_1, glass_2, glass_3]
  - [right_of, lime_bowl, glass_3]
  - ['on', lime, lime_bowl]
  - [right_of, jigger, shaker]
  - [in_front_of, bar_spoon, shaker]
  - [right_of, napkins, lime_bowl]
category: like_name
