id: lang4-baking-13
scene: scenes/baker_counter.yaml
instruction: "move the brown egg onto the board"
expect: []
expect_refusal: true
why: "two brown eggs (one in the small bowl, one on the counter): the colour does not pick one"
category: refusal
tags: [ambiguous, colour]
