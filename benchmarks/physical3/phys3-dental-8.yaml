id: phys3-dental-8
scene: scenes/dental_tray.yaml
instruction: put the rinse cup in the kidney dish
expect: []
expect_refusal: true
why: there are two rinse cups (blue and white) and nothing says which
category: refusal
tags: [ambiguous]
