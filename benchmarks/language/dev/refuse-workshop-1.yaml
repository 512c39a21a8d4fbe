id: refuse-workshop-1
category: refusal
tags: [refusal]
scene: ../scenes/workshop.yaml
instruction: put the screwdriver in the crate
why: two screwdrivers
expect: []
expect_refusal: true
