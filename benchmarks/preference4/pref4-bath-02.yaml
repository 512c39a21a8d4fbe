# yesterday = 2025-03-10; the comb is missing from the table (nothing to do), the shampoo has no rule.
id: pref4-bath-02
scene: scenes/bath_messy2.yaml
memory:
  - scenes/bath_guests.yaml
  - scenes/bath_daily.yaml
today: 2025-03-11
instruction: "could you please put everything back the way it was yesterday?"
expect:
  - all: [["on", soap, soap_dish], ["on", lotion, tray], [in_front_of, toothpaste, tooth_cup], [left_of, hairbrush, soap_dish]]
category: preference
tags: [dated-memory, yesterday, missing-object, no-rule-left, polite]
