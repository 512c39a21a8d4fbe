# newest memory (10 March) decides; the pink razor is new: it goes with the razor;
# the nail clippers have no rule and must stay where they are.
id: pref4-bath-01
scene: scenes/bath_messy1.yaml
memory:
  - scenes/bath_guests.yaml
  - scenes/bath_daily.yaml
today: 2025-03-11
instruction: "tidy up the counter"
expect:
  - all: [["on", soap, soap_dish], ["on", lotion, tray], [in_front_of, toothpaste, tooth_cup], [in_front_of, comb, tissue_box], [in_front_of, razor_1, comb], [near, razor_2, razor_1]]
category: preference
tags: [tidy, newest-memory, unseen-same-label, no-rule-left, on-top-of-anchor, terse]
