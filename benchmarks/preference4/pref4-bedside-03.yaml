# named arrangement "reading" (older); hand cream (home by bedtime rules) moves to the lamp.
id: pref4-bedside-03
scene: scenes/bedside_c1.yaml
memory:
  - scenes/bedside_reading.yaml
  - scenes/bedside_bedtime.yaml
today: 2025-06-06
instruction: "set it up for reading"
expect:
  - all: [[left_of, glasses_case, book], [in_front_of, hand_cream, lamp], ["on", phone, charger], ["on", glass, coaster], [behind, earplugs, book]]
category: preference
tags: [named-memory, older-memory, no-rule-left]
