id: pref3-bar-02
scene: scenes/bar_now_1.yaml
instruction: limes in the bowl like always
memory: [scenes/bar_mem_martini.yaml, scenes/bar_mem_party.yaml]
today: 2026-12-21
expect:
- all:
  - ['on', lime, lime_bowl]
category: where_it_belongs
