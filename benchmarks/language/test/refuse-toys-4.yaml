id: refuse-toys-4
category: refusal
tags: [refusal]
scene: ../scenes/toys.yaml
instruction: put the ball 5 centimetres behind the doll
why: distances are not SPEC relations
expect: []
expect_refusal: true
