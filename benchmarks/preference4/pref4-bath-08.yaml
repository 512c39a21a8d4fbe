id: pref4-bath-08
scene: scenes/bath_messy1.yaml
memory:
  - scenes/bath_guests.yaml
  - scenes/bath_daily.yaml
today: 2025-03-11
instruction: "put it all back like last time, but the nail clippers go in the tray"
expect:
  - all: [["on", soap, soap_dish], ["on", lotion, tray], [in_front_of, toothpaste, tooth_cup], [in_front_of, comb, tissue_box], [in_front_of, razor_1, comb], [near, razor_2, razor_1], ["on", nail_clippers, tray]]
category: preference
tags: [like-last-time, mixed-explicit, unseen-same-label, no-rule-given-place]
