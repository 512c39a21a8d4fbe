id: refuse-breakfast-2
category: refusal
tags: [refusal]
scene: ../scenes/breakfast.yaml
instruction: put the knife in the middle of the plate
why: no middle relation
expect: []
expect_refusal: true
