id: refuse-workshop-2
category: refusal
tags: [refusal]
scene: ../scenes/workshop.yaml
instruction: put the yellow one next to the hammer
why: screwdriver_1 and tape_measure are yellow
expect: []
expect_refusal: true
