id: lang4-sewing-07
scene: scenes/sewing_table.yaml
instruction: "stick the needle in the pincushion"
expect: []
expect_refusal: true
why: "there is no needle on the table"
category: refusal
tags: [not-on-table]
