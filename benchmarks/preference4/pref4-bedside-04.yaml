id: pref4-bedside-04
scene: scenes/bedside_c1.yaml
memory:
  - scenes/bedside_reading.yaml
  - scenes/bedside_bedtime.yaml
today: 2025-06-06
instruction: "make it like it was on tuesday"
expect: []
expect_refusal: true
why: "today is Friday 6 June; remembered arrangements are from Sunday 1 June and Thursday 5 June, none from Tuesday"
category: preference
tags: [refusal, no-such-memory, dated-memory, weekday]
