id: refuse-garden-4
category: refusal
tags: [refusal]
scene: ../scenes/garden.yaml
instruction: put the pepper opposite the garlic
why: no opposite relation
expect: []
expect_refusal: true
