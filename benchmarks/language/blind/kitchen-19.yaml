id: kitchen-19
scene: scenes/kitchen_after_shopping.yaml
category: refusal
instruction: "arrange the apples in a triangle around the tins"
expect: []
expect_refusal: true
why: "\"in a triangle\" is not a contract relation"
tags: [out-of-contract]
