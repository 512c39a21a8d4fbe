id: p2-office-stapler-pencup
scene: scenes/office_supply_shelf.yaml
category: container
instruction: "put the stapler in the pen cup"
expect: []
expect_refusal: true
why: "the stapler is 15 x 4 cm; the pen cup is 7.4 cm across inside and already holds two pens, so it cannot go in"
tags: ["does-not-fit"]
