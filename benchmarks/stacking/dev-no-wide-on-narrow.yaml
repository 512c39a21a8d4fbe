id: dev-no-wide-on-narrow
category: impossible
scene: scenes/blocks_and_plate.yaml
instruction: put the plank on the blue block
tags: [dev, wide-on-narrow]
expect: []
expect_refusal: true
