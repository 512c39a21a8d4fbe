id: refuse-fruit-6
category: refusal
tags: [refusal]
scene: ../scenes/fruit.yaml
instruction: stack the fruit in a pyramid
why: no pyramid relation
expect: []
expect_refusal: true
