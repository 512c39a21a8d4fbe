id: bar-18
scene: scenes/bar_counter.yaml
category: refusal
instruction: "stack the pint glass on top of the beer bottle"
expect: []
expect_refusal: true
why: "a bottle neck is not stackable (stackable: false); nothing can rest on it"
tags: [impossible]
