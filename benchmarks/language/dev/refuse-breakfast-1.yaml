id: refuse-breakfast-1
category: refusal
tags: [refusal]
scene: ../scenes/breakfast.yaml
instruction: put the fork inside the egg
why: the egg is not a support (an ellipsoid is not stackable either)
expect: []
expect_refusal: true
