id: refuse-fruit-4
category: refusal
tags: [refusal]
scene: ../scenes/fruit.yaml
instruction: peel the banana
why: not a placement
expect: []
expect_refusal: true
