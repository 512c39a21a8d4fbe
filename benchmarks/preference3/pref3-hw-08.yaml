id: pref3-hw-08
scene: scenes/hw_now_3.yaml
instruction: make it like it was on thursday
memory: [scenes/hw_mem_friday.yaml, scenes/hw_mem_sunday.yaml]
today: 2026-12-21
expect: []
expect_refusal: true
why: no arrangement was recorded on thursday 2026-12-17 (only friday and sunday)
category: refusal
tags: [no_such_day]
