id: lang4-baking-09
scene: scenes/baker_counter.yaml
instruction: "stack the flour on the white egg"
expect: []
expect_refusal: true
why: "an egg is round (ellipsoid): nothing can rest on it, and the 1 kg bag would crush it"
category: refusal
tags: [impossible, stacking]
