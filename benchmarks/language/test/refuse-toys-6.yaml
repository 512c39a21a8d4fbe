id: refuse-toys-6
category: refusal
tags: [refusal]
scene: ../scenes/toys.yaml
instruction: put it in the basket
why: the pronoun refers to nothing
expect: []
expect_refusal: true
