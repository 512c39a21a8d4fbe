id: refuse-workshop-3
category: refusal
tags: [refusal]
scene: ../scenes/workshop.yaml
instruction: hang the hammer above the crate
why: no above relation
expect: []
expect_refusal: true
