id: pref3-bar-09
scene: scenes/bar_now_1.yaml
instruction: put the glass back
memory: [scenes/bar_mem_martini.yaml, scenes/bar_mem_party.yaml]
today: 2026-12-21
expect: []
expect_refusal: true
why: two glasses are out of the row and nothing says which
category: refusal
tags: [ambiguous]
