id: dev-no-fit
category: impossible
scene: scenes/stacked_kitchen.yaml
instruction: put the apple in the jar
tags: [dev, container-too-small]
expect: []
expect_refusal: true
