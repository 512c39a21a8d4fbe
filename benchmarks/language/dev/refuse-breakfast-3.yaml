id: refuse-breakfast-3
category: refusal
tags: [refusal]
scene: ../scenes/breakfast.yaml
instruction: put the cup on the plate
why: no cup
expect: []
expect_refusal: true
