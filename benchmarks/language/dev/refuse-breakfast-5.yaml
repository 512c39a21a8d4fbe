id: refuse-breakfast-5
category: refusal
tags: [refusal]
scene: ../scenes/breakfast.yaml
instruction: arrange the cutlery in a circle around the plate
why: no circle relation
expect: []
expect_refusal: true
