id: pref4-bedside-06
scene: scenes/bedside_c1.yaml
memory:
  - scenes/bedside_reading.yaml
  - scenes/bedside_bedtime.yaml
today: 2025-06-06
instruction: "glass back on the coaster pls"
expect:
  - all: [["on", glass, coaster]]
category: preference
tags: [where-it-belongs, single, casual]
