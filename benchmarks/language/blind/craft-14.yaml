id: craft-14
scene: scenes/craft_table.yaml
category: refusal
instruction: "put the ball of yarn in the basket"
expect: []
expect_refusal: true
why: "three balls of yarn (red, blue, grey) and nothing says which one"
tags: [ambiguous]
