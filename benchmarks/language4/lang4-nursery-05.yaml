id: lang4-nursery-05
scene: scenes/nursery_changing_table.yaml
instruction: "open the wipes and hand me one"
expect: []
expect_refusal: true
why: "opening a packet and handing over are not placements on the table"
category: refusal
tags: [outside-relations]
