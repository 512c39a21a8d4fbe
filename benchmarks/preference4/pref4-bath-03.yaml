# named arrangement "guests" (older than the newest one); the soap dish itself moves forward 4 cm.
id: pref4-bath-03
scene: scenes/bath_messy2.yaml
memory:
  - scenes/bath_guests.yaml
  - scenes/bath_daily.yaml
today: 2025-03-11
instruction: "set the counter up like when we had guests over"
expect:
  - all: [["on", soap, soap_dish], [in_front_of, lotion, soap_dish], [right_of, soap_dish, hairbrush], [in_front_of, toothpaste, tooth_cup], [left_of, hairbrush, soap_dish]]
category: preference
tags: [named-memory, older-memory, missing-object, no-rule-left]
