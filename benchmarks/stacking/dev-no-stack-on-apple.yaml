id: dev-no-stack-on-apple
category: impossible
scene: scenes/blocks_and_plate.yaml
instruction: put the blue block on the apple
tags: [dev, not-stackable]
expect: []
expect_refusal: true
