id: lang4-craft-08
scene: scenes/craft_table.yaml
instruction: "put the tray in the bowl"
expect: []
expect_refusal: true
why: "the tray is 30 x 20 cm: wider than the RG2 opens on both sides, not a container with a rim, and three times the size of the 10 cm bowl"
category: refusal
tags: [impossible]
