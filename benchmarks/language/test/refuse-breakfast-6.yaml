id: refuse-breakfast-6
category: refusal
tags: [refusal]
scene: ../scenes/breakfast.yaml
instruction: put the toast underneath the plate
why: no under relation
expect: []
expect_refusal: true
