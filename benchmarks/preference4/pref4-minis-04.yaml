id: pref4-minis-04
scene: scenes/minis_c1.yaml
memory:
  - scenes/minis_batch.yaml
  - scenes/minis_base.yaml
today: 2025-07-14
instruction: "set it up like on the 10th"
expect: []
expect_refusal: true
why: "remembered arrangements are from 9 and 12 July; there is none from the 10th"
category: preference
tags: [refusal, no-such-memory, dated-memory, day-of-month]
