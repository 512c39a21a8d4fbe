id: lang3-pharmacy-10
scene: scenes/pharmacy.yaml
instruction: put the receipt in the basket
expect: []
expect_refusal: true
why: the receipt is a 1 mm sheet, too thin to pick
category: refusal
tags: [impossible]
