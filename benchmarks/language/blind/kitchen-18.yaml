id: kitchen-18
scene: scenes/kitchen_after_shopping.yaml
category: refusal
instruction: "put the milk and the cream cheese in the fridge"
expect: []
expect_refusal: true
why: "there is no fridge on the table; the goal is outside the workspace"
tags: [missing-object]
