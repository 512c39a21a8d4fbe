id: lang3-pharmacy-08
scene: scenes/pharmacy.yaml
instruction: put the insulin pen in the fridge
expect: []
expect_refusal: true
why: no insulin pen and no fridge here
category: refusal
tags: [unknown_object]
