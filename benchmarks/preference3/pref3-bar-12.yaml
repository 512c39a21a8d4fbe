id: pref3-bar-12
scene: scenes/bar_now_1.yaml
instruction: could you put the jigger and the limes back the way they were for the party?
memory: [scenes/bar_mem_martini.yaml, scenes/bar_mem_party.yaml]
today: 2026-12-21
expect:
- all:
  - [in_front_of, jigger, ice_bucket]
  - ['on', lime, lime_bowl]
category: like_name
tags: [restore_some]
