id: pref4-potting-04
scene: scenes/potting_c2.yaml
memory:
  - scenes/potting_sowing.yaml
  - scenes/potting_base.yaml
today: 2025-04-14
instruction: "put the trowel away"
expect: []
expect_refusal: true
why: "the trowel is remembered (in the caddy) but it is not on the bench now: there is nothing to move"
category: preference
tags: [refusal, missing-object, not-in-scene]
