id: refuse-desk-2
category: refusal
tags: [refusal]
scene: ../scenes/desk.yaml
instruction: put the pen in the middle of the table
why: no SPEC relation
expect: []
expect_refusal: true
