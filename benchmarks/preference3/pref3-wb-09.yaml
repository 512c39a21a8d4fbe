id: pref3-wb-09
scene: scenes/wb_now_1.yaml
instruction: set it up like the 16th
memory: [scenes/wb_mem_monday.yaml, scenes/wb_mem_saturday.yaml]
today: 2026-12-21
expect: []
expect_refusal: true
why: nothing was recorded on 2026-12-16 (only the 14th and the 19th)
category: refusal
tags: [no_such_day]
