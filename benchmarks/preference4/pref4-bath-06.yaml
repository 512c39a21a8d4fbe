# hairbrush home is the same in both memories; lotion stays where it lies (0.05,-0.03).
id: pref4-bath-06
scene: scenes/bath_messy2.yaml
memory:
  - scenes/bath_guests.yaml
  - scenes/bath_daily.yaml
today: 2025-03-11
instruction: "Put the hairbrush back where it belongs."
expect:
  - all: [[left_of, hairbrush, soap_dish], [in_front_of, hairbrush, lotion]]
category: preference
tags: [where-it-belongs, single]
