id: kids-18
scene: scenes/kids_play_table.yaml
category: refusal
instruction: "put the plate in the sippy cup"
expect: []
expect_refusal: true
why: "a 20 cm plate cannot go into a 7 cm sippy cup (which is not a container)"
tags: [impossible]
