id: refuse-fruit-5
category: refusal
tags: [refusal]
scene: ../scenes/fruit.yaml
instruction: put the apple at the centre of the table
why: no centre relation
expect: []
expect_refusal: true
