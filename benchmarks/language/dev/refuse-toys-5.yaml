id: refuse-toys-5
category: refusal
tags: [refusal]
scene: ../scenes/toys.yaml
instruction: throw the ball across the room
why: not a placement
expect: []
expect_refusal: true
