id: pref2-dine-01
category: restore
scene: scenes/dining_now_1.yaml
memory: [scenes/dining_2026-12-13.yaml, scenes/dining_date_night.yaml, scenes/dining_2026-12-20.yaml]
today: 2026-12-21
instruction: put everything back like it was
expect:
  - all:
      - [left_of, napkin, plate]
      - ["on", fork, napkin]
      - [right_of, knife, plate]
      - [right_of, spoon, knife]
      - [behind, water_glass, knife]
      - [behind, salt_shaker, plate]
      - [behind, pepper_shaker, plate]
      - [together, salt_shaker, pepper_shaker]
may_move: []
why: "latest (12-20): fork lying on the napkin left of the plate; the wine bottle has no rule and stays"
tags: [latest-wins, extra-object]
