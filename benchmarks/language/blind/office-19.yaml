id: office-19
scene: scenes/home_office.yaml
category: refusal
instruction: "move the yellow thing next to the laptop"
expect: []
expect_refusal: true
why: "two yellow things: the highlighter and the sticky notes"
tags: [ambiguous, colour]
