id: lang4-workbench-05
scene: scenes/garage_workbench.yaml
instruction: "put the hammer in the jar next to the drill"
expect: []
expect_refusal: true
why: "the hammer is 30 cm long; the jar is 8 cm across"
category: refusal
tags: [impossible, relation-reference]
