id: pref4-bath-10
scene: scenes/bath_messy1.yaml
memory:
  - scenes/bath_guests.yaml
  - scenes/bath_daily.yaml
today: 2025-03-11
instruction: "put away the toothpaste and the comb"
expect:
  - all: [[in_front_of, toothpaste, tooth_cup], [in_front_of, comb, tissue_box], ["off", comb, tissue_box]]
category: preference
tags: [put-away, partial, on-top-of-anchor]
