id: pref4-potting-05
scene: scenes/potting_c3.yaml
memory:
  - scenes/potting_sowing.yaml
  - scenes/potting_base.yaml
today: 2025-04-14
instruction: "put the seed packets back where they were"
expect: []
expect_refusal: true
why: "seed packets are 2 mm flat paper: the gripper cannot pick them"
category: preference
tags: [refusal, impossible, unpickable-flat]
