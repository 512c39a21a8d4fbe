id: craft-17
scene: scenes/craft_table.yaml
category: refusal
instruction: "can you put the yellow thing in the tin?"
expect: []
expect_refusal: true
why: "two yellow things: the tape measure and the craft knife handle"
tags: [ambiguous, colour]
