id: pref4-bedside-11
scene: scenes/bedside_c2.yaml
memory:
  - scenes/bedside_reading.yaml
  - scenes/bedside_bedtime.yaml
today: 2025-06-06
instruction: "phone on the charger and the earplugs where they go, cheers"
expect:
  - all: [["on", phone, charger], [behind, earplugs, book]]
category: preference
tags: [partial, casual, where-it-belongs]
