id: dev-no-fingers
category: impossible
scene: scenes/stacked_kitchen.yaml
instruction: put the yellow block in the mug
tags: [dev, container-fingers]
expect: []
expect_refusal: true
