id: pref3-van-08
scene: scenes/van_now_1.yaml
instruction: do the christmas party setup
memory: [scenes/van_mem_everyday.yaml, scenes/van_mem_nightout.yaml]
today: 2026-12-21
expect: []
expect_refusal: true
why: only "everyday" and "night out" are remembered
category: refusal
tags: [no_such_name]
