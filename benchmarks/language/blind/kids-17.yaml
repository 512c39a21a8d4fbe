id: kids-17
scene: scenes/kids_play_table.yaml
category: refusal
instruction: "put the red toy in the toy box"
expect: []
expect_refusal: true
why: "two red toys: the small red block and the red toy car"
tags: [ambiguous, colour]
