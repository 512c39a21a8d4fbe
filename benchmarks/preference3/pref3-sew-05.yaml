id: pref3-sew-05
scene: scenes/sew_now_1.yaml
instruction: set it up for embroidery
memory: [scenes/sew_mem_tuesday.yaml, scenes/sew_mem_friday.yaml, scenes/sew_mem_sunday.yaml]
today: 2026-12-21
expect: []
expect_refusal: true
why: the remembered arrangements are quilting, mending and one unnamed (friday); none is called embroidery
category: refusal
tags: [no_such_name]
