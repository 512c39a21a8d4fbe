id: pref3-bar-07
scene: scenes/bar_now_1.yaml
instruction: napkins back where they were
memory: [scenes/bar_mem_martini.yaml, scenes/bar_mem_party.yaml]
today: 2026-12-21
expect: []
expect_refusal: true
why: 'the cocktail napkins are a 4 mm stack, 12 x 12 cm: too thin and too wide for the RG2'
category: refusal
tags: [impossible]
