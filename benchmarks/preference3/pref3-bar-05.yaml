id: pref3-bar-05
scene: scenes/bar_now_2.yaml
instruction: tidy the cart like last time
memory: [scenes/bar_mem_martini.yaml, scenes/bar_mem_party.yaml]
today: 2026-12-21
expect:
- all:
  - ['on', lime, lime_bowl]
  - ['on', lemon, lime_bowl]
  - [in_front_of, jigger, ice_bucket]
why: the lemon was never seen but limes go in the bowl; the sunglasses have no rule; the shaker is missing
category: restore_all
tags: [unseen_category, no_rule, missing_object]
