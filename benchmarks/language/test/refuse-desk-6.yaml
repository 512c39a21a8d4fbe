id: refuse-desk-6
category: refusal
tags: [refusal]
scene: ../scenes/desk.yaml
instruction: put the pen in the mug
why: the mug is not a support
expect: []
expect_refusal: true
