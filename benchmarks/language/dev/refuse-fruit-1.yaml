id: refuse-fruit-1
category: refusal
tags: [refusal]
scene: ../scenes/fruit.yaml
instruction: put the red one in the bowl
why: apple and strawberry are red
expect: []
expect_refusal: true
