id: refuse-desk-9
category: refusal
tags: [refusal]
scene: ../scenes/desk.yaml
instruction: rotate the phone by 90 degrees
why: no rotation relation
expect: []
expect_refusal: true
