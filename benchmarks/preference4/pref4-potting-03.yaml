id: pref4-potting-03
scene: scenes/potting_c1.yaml
memory:
  - scenes/potting_sowing.yaml
  - scenes/potting_base.yaml
today: 2025-04-14
instruction: "gloves back on the soil bag"
expect:
  - all: [["on", gloves, soil_bag]]
category: preference
tags: [where-it-belongs, single, terse]
