id: lang4-sewing-09
scene: scenes/sewing_table.yaml
instruction: "put the blue fabric in the sewing box"
expect: []
expect_refusal: true
why: "the blue fabric lies flat (3 mm thick, 20 x 15 cm): the RG2 has no side to grip"
category: refusal
tags: [impossible, colour]
