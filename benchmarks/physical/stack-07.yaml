id: phys-stack-07
category: stack
tags: [refusal, not-stackable]
scene: scenes/blocks.yaml
instruction: put the small block on top of the ball
expect_refusal: true
why: nothing can rest on a ball
expect: []
