# "charger" = the charging pad.
id: pref4-bedside-02
scene: scenes/bedside_c1.yaml
memory:
  - scenes/bedside_reading.yaml
  - scenes/bedside_bedtime.yaml
today: 2025-06-06
instruction: "put my phone back on its charger"
expect:
  - all: [["on", phone, charger]]
category: preference
tags: [where-it-belongs, single, synonym]
