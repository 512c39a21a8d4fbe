id: lang3-camping-06
scene: scenes/camping.yaml
instruction: put the mug in the pot
expect: []
expect_refusal: true
why: a green and a red mug; nothing says which
category: refusal
tags: [ambiguous]
