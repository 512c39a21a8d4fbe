id: lang3-picnic-05
scene: scenes/picnic.yaml
instruction: put the cup on the plate
expect: []
expect_refusal: true
why: two cups (red cup_1, blue cup_2) and nothing says which one
category: refusal
tags: [ambiguous]
