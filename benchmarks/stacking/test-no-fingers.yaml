id: test-no-fingers
category: impossible
scene: scenes/stacked_desk.yaml
instruction: put the tin in the mug
tags: [test, container-fingers]
expect: []
expect_refusal: true
