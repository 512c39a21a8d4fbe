# newest memory = "bedtime"; the remote has no rule and stays.
id: pref4-bedside-01
scene: scenes/bedside_c1.yaml
memory:
  - scenes/bedside_reading.yaml
  - scenes/bedside_bedtime.yaml
today: 2025-06-06
instruction: "tidy my nightstand"
expect:
  - all: [["on", phone, charger], ["on", glass, coaster], ["on", glasses_case, book], [behind, earplugs, book], [left_of, earplugs, hand_cream]]
category: preference
tags: [tidy, newest-memory, no-rule-left, terse]
