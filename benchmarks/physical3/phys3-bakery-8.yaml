id: phys3-bakery-8
scene: scenes/bakery_counter.yaml
instruction: put the cake box on the tray
expect: []
expect_refusal: true
why: 'the cake box is a closed 24 x 22 cm box: both sides wider than the 11 cm stroke and no rim to hold'
category: refusal
tags: [impossible, no-rim]
