id: refuse-garden-3
category: refusal
tags: [refusal]
scene: ../scenes/garden.yaml
instruction: cut the zucchini on the board
why: cutting is not a placement
expect: []
expect_refusal: true
