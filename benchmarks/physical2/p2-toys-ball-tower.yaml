id: p2-toys-ball-tower
scene: scenes/toddler_toy_table.yaml
category: stack
instruction: "build a tower with the ball at the bottom and the yellow block on top of it"
expect: []
expect_refusal: true
why: "nothing can rest on a ball (round, not stackable); the stated order cannot stand"
tags: ["impossible-order", "not-stackable"]
