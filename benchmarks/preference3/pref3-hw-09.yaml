id: pref3-hw-09
scene: scenes/hw_now_1.yaml
instruction: put the pencil back in the case
memory: [scenes/hw_mem_friday.yaml, scenes/hw_mem_sunday.yaml]
today: 2026-12-21
expect: []
expect_refusal: true
why: both pencils are out of the case and nothing says which one
category: refusal
tags: [ambiguous]
