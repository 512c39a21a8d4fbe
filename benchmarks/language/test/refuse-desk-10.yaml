id: refuse-desk-10
category: refusal
tags: [refusal]
scene: ../scenes/desk.yaml
instruction: move the tape to the left
why: no reference object
expect: []
expect_refusal: true
