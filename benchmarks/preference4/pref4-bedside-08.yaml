# "the earplugs" = the earplug case.
id: pref4-bedside-08
scene: scenes/bedside_c1.yaml
memory:
  - scenes/bedside_reading.yaml
  - scenes/bedside_bedtime.yaml
today: 2025-06-06
instruction: "only the glasses case and the earplugs, please"
expect:
  - all: [["on", glasses_case, book], [behind, earplugs, book], [left_of, earplugs, hand_cream]]
category: preference
tags: [partial, polite, synonym]
