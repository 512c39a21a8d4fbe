# "the razors" = razor_1 (remembered) and the new pink razor_2 (same label, goes with it).
id: pref4-bath-05
scene: scenes/bath_messy1.yaml
memory:
  - scenes/bath_guests.yaml
  - scenes/bath_daily.yaml
today: 2025-03-11
instruction: "just the razors, leave everything else"
expect:
  - all: [[in_front_of, razor_1, tissue_box], [near, razor_2, razor_1], [left_of, razor_1, hairbrush]]
category: preference
tags: [partial, put-away-category, unseen-same-label, terse]
