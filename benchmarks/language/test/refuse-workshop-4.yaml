id: refuse-workshop-4
category: refusal
tags: [refusal]
scene: ../scenes/workshop.yaml
instruction: put the wrench in the corner of the table
why: no corner relation
expect: []
expect_refusal: true
