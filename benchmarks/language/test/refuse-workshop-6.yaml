id: refuse-workshop-6
category: refusal
tags: [refusal]
scene: ../scenes/workshop.yaml
instruction: put the pliers at the edge of the table
why: no edge relation
expect: []
expect_refusal: true
