id: pref3-wb-05
scene: scenes/wb_now_2.yaml
instruction: put the grinder back where it was
memory: [scenes/wb_mem_monday.yaml, scenes/wb_mem_saturday.yaml]
today: 2026-12-21
expect: []
expect_refusal: true
why: the bench grinder weighs 8 kg and is 26 x 16 cm with no rim; the RG2 cannot pick it (it was pushed 3 cm forward)
category: refusal
tags: [impossible]
