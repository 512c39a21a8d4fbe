id: lang3-camping-12
scene: scenes/camping.yaml
instruction: put the knife in the left mug
expect: []
expect_refusal: true
why: a 10 cm knife lying flat does not fit inside a mug's 7.5 cm opening
category: refusal
tags: [impossible, leftmost]
