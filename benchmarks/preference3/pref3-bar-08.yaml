id: pref3-bar-08
scene: scenes/bar_now_1.yaml
instruction: set the cart up like new year's eve
memory: [scenes/bar_mem_martini.yaml, scenes/bar_mem_party.yaml]
today: 2026-12-21
expect: []
expect_refusal: true
why: only "martini night" and "party" are remembered
category: refusal
tags: [no_such_name]
