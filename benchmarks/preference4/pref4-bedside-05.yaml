id: pref4-bedside-05
scene: scenes/bedside_c1.yaml
memory:
  - scenes/bedside_reading.yaml
  - scenes/bedside_bedtime.yaml
today: 2025-06-06
instruction: "put the remote back where it goes"
expect: []
expect_refusal: true
why: "the remote is in no remembered arrangement: no rule says where it belongs (\"I don't know where the remote belongs\")"
category: preference
tags: [refusal, no-rule, dont-know]
