id: lang2-sewing-15
scene: scenes/sewing_corner.yaml
instruction: "Put the knitting needles in the basket."
expect: []
expect_refusal: true
category: refusal
why: "there are no knitting needles on the table"
tags: [neutral, sewing_corner]
