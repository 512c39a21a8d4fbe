# "last night" = 5 June ("bedtime"); the hand cream is not on the table; the lip balm has no rule.
id: pref4-bedside-07
scene: scenes/bedside_c2.yaml
memory:
  - scenes/bedside_reading.yaml
  - scenes/bedside_bedtime.yaml
today: 2025-06-06
instruction: "put it back the way it was last night"
expect:
  - all: [["on", glasses_case, book], ["on", phone, charger], [behind, earplugs, book]]
category: preference
tags: [dated-memory, yesterday, missing-object, no-rule-left]
