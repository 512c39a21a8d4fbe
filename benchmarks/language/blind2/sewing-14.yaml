id: lang2-sewing-14
scene: scenes/sewing_corner.yaml
instruction: "put the blue thing in the basket"
expect: []
expect_refusal: true
category: refusal
why: "two blue things: the blue ball of yarn and the blue button tin"
tags: [child, sewing_corner]
