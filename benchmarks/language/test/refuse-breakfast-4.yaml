id: refuse-breakfast-4
category: refusal
tags: [refusal]
scene: ../scenes/breakfast.yaml
instruction: switch the fork and the knife
why: no swap relation
expect: []
expect_refusal: true
