id: refuse-fruit-3
category: refusal
tags: [refusal]
scene: ../scenes/fruit.yaml
instruction: put the orange in the bowl
why: no orange
expect: []
expect_refusal: true
