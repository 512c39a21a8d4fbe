id: refuse-garden-1
category: refusal
tags: [refusal]
scene: ../scenes/garden.yaml
instruction: put the tomato on the board
why: two tomatoes
expect: []
expect_refusal: true
