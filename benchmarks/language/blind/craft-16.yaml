id: craft-16
scene: scenes/craft_table.yaml
category: refusal
instruction: "arrange the paint pots in a circle around the tin"
expect: []
expect_refusal: true
why: "\"in a circle\" is not one of the contract relations"
tags: [out-of-contract]
