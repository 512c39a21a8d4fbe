id: pref3-bar-13
scene: scenes/bar_now_2.yaml
instruction: limes back in the bowl, leave the rest
memory: [scenes/bar_mem_martini.yaml, scenes/bar_mem_party.yaml]
today: 2026-12-21
expect:
- all:
  - ['on', lime, lime_bowl]
why: 'only the limes: the lemon and the jigger stay where they are'
category: restore_some
