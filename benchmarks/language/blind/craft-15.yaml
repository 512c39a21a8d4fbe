id: craft-15
scene: scenes/craft_table.yaml
category: refusal
instruction: "put the basket in the sewing tin"
expect: []
expect_refusal: true
why: "the 30x20 cm basket cannot fit into a 22 cm tin"
tags: [impossible]
