id: refuse-toys-1
category: refusal
tags: [refusal]
scene: ../scenes/toys.yaml
instruction: put the block in the basket
why: two blocks
expect: []
expect_refusal: true
