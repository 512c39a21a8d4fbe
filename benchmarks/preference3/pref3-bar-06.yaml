id: pref3-bar-06
scene: scenes/bar_now_2.yaml
instruction: and the lemon? put it away
memory: [scenes/bar_mem_martini.yaml, scenes/bar_mem_party.yaml]
today: 2026-12-21
expect:
- all:
  - ['on', lemon, lime_bowl]
category: unseen_category
