id: refuse-desk-3
category: refusal
tags: [refusal]
scene: ../scenes/desk.yaml
instruction: move the stapler 10 cm to the right
why: distances are not SPEC relations
expect: []
expect_refusal: true
