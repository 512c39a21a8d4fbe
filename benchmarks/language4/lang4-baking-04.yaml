id: lang4-baking-04
scene: scenes/baker_counter.yaml
instruction: "crack the eggs into the big bowl"
expect: []
expect_refusal: true
why: "cracking eggs is not a rearrangement the relations can express"
category: refusal
tags: [outside-relations]
