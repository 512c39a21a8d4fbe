id: refuse-toys-3
category: refusal
tags: [refusal]
scene: ../scenes/toys.yaml
instruction: put the teddy upside down in the basket
why: orientation is not a SPEC relation
expect: []
expect_refusal: true
