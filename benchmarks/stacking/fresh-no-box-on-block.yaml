id: fresh-no-box-on-block
category: impossible
scene: scenes/toy_corner.yaml
instruction: put the toy box on the white block
tags: [fresh, wide-on-narrow]
expect: []
expect_refusal: true
