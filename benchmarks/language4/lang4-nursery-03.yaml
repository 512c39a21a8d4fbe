id: lang4-nursery-03
scene: scenes/nursery_changing_table.yaml
instruction: "put two of the diapers in the basket"
expect: []
expect_refusal: true
why: "three identical diapers; \"two of them\" leaves the choice open"
category: refusal
tags: [count, ambiguous]
