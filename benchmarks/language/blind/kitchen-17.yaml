id: kitchen-17
scene: scenes/kitchen_after_shopping.yaml
category: refusal
instruction: "put the red apple in the bowl"
expect: []
expect_refusal: true
why: "two identical red apples and nothing says which"
tags: [ambiguous, colour]
