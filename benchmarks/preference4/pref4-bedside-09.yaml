id: pref4-bedside-09
scene: scenes/bedside_c1.yaml
memory:
  - scenes/bedside_reading.yaml
  - scenes/bedside_bedtime.yaml
today: 2025-06-06
instruction: "put everything back like yesterday, then put the remote in front of the lamp"
expect:
  - all: [["on", phone, charger], ["on", glass, coaster], ["on", glasses_case, book], [behind, earplugs, book], [left_of, earplugs, hand_cream]]
  - all: [[in_front_of, remote, lamp]]
category: preference
tags: [dated-memory, yesterday, sequential, mixed-explicit, no-rule-given-place]
