id: office-20
scene: scenes/home_office.yaml
category: refusal
instruction: "Put the mug on the mouse pad."
expect: []
expect_refusal: true
why: "two mugs (white and black), nothing says which"
tags: [ambiguous]
