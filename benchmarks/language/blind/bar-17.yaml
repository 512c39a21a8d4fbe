id: bar-17
scene: scenes/bar_counter.yaml
category: refusal
instruction: "Pop the can on the tray."
expect: []
expect_refusal: true
why: "two cans (red and silver), nothing says which"
tags: [ambiguous]
