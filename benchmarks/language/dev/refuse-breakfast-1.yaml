id: refuse-breakfast-1
category: refusal
tags: [refusal]
scene: ../scenes/breakfast.yaml
instruction: put the egg on the fork
why: the fork is not a support
expect: []
expect_refusal: true
