id: refuse-workshop-5
category: refusal
tags: [refusal]
scene: ../scenes/workshop.yaml
instruction: line up the tools in a row
why: no row relation
expect: []
expect_refusal: true
