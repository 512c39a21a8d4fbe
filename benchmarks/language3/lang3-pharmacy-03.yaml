id: lang3-pharmacy-03
scene: scenes/pharmacy.yaml
instruction: put the orange pill bottle in the basket
expect: []
expect_refusal: true
why: two orange pill bottles, nothing says which
category: refusal
tags: [ambiguous, color]
