id: lang4-workbench-04
scene: scenes/garage_workbench.yaml
instruction: "put the jar on the tray"
expect: []
expect_refusal: true
why: "two identical jars (screws and nails) and nothing in the sentence picks one"
category: refusal
tags: [ambiguous]
