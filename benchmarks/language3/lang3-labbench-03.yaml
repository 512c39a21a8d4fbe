id: lang3-labbench-03
scene: scenes/lab_bench.yaml
instruction: put the scalpel in the big beaker
expect: []
expect_refusal: true
why: a 14 cm scalpel lying flat cannot fit inside a 9 cm beaker (the gripper cannot stand it upright)
category: refusal
tags: [impossible]
