id: pref4-bath-04
scene: scenes/bath_messy1.yaml
memory:
  - scenes/bath_daily.yaml
today: 2025-03-11
instruction: "soap back where it goes pls"
expect:
  - all: [["on", soap, soap_dish]]
category: preference
tags: [where-it-belongs, single, casual]
