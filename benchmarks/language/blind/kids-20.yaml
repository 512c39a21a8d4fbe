id: kids-20
scene: scenes/kids_play_table.yaml
category: refusal
instruction: "put the duck exactly 5 cm to the left of the car"
expect: []
expect_refusal: true
why: "a metric offset is outside the contract relations"
tags: [out-of-contract]
