id: pref4-bath-09
scene: scenes/bath_messy2.yaml
memory:
  - scenes/bath_daily.yaml
today: 2025-03-11
instruction: "tidy teh countr plz"
expect:
  - all: [["on", soap, soap_dish], ["on", lotion, tray], [in_front_of, toothpaste, tooth_cup], [left_of, hairbrush, soap_dish]]
category: preference
tags: [tidy, typo, missing-object, no-rule-left]
