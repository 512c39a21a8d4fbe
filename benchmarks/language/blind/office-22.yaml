id: office-22
scene: scenes/home_office.yaml
category: refusal
instruction: "plug the charger in and put it next to the laptop"
expect: []
expect_refusal: true
why: "there is no charger on the desk (and plugging in is not a rearrangement)"
tags: [missing-object]
