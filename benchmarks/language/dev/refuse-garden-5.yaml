id: refuse-garden-5
category: refusal
tags: [refusal]
scene: ../scenes/garden.yaml
instruction: put the courgette below the board
why: no below relation
expect: []
expect_refusal: true
