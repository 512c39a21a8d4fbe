id: refuse-toys-2
category: refusal
tags: [refusal]
scene: ../scenes/toys.yaml
instruction: put the toy car on the teddy bear
why: the teddy is not a support
expect: []
expect_refusal: true
