id: bar-16
scene: scenes/bar_counter.yaml
category: refusal
instruction: "put the shortest glass next to the shaker"
expect: []
expect_refusal: true
why: "the two tumblers are equally short (9 cm) and nothing else distinguishes them"
tags: [comparison, ambiguous]
