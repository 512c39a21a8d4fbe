id: refuse-desk-4
category: refusal
tags: [refusal]
scene: ../scenes/desk.yaml
instruction: swap the pen and the marker
why: no swap relation
expect: []
expect_refusal: true
