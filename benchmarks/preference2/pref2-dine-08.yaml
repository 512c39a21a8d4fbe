id: pref2-dine-08
category: partial
scene: scenes/dining_now_2.yaml
memory: [scenes/dining_2026-12-13.yaml, scenes/dining_2026-12-20.yaml]
today: 2026-12-21
instruction: do it like last time
expect:
  - all:
      - [left_of, napkin, plate]
      - ["on", fork, napkin]
      - [right_of, knife, plate]
      - [behind, water_glass, knife]
      - [behind, salt_shaker, plate]
      - [behind, pepper_shaker, plate]
      - [together, salt_shaker, pepper_shaker]
may_move: []
why: "last time = 12-20; spoon is missing today; wine glass and candle were not in those memories: no rule, they stay"
tags: [missing-objects, extra-object]
