id: phys3-bakery-9
scene: scenes/bakery_counter.yaml
instruction: put the cake tin into the cookie tin
expect: []
expect_refusal: true
why: a 20 cm round tin cannot go into a 12 cm tin
category: refusal
tags: [impossible, too-big]
