id: pref2-dine-09
category: no-rule
scene: scenes/dining_now_1.yaml
memory: [scenes/dining_2026-12-20.yaml]
today: 2026-12-21
instruction: tidy up the table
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
why: "the wine bottle was never remembered on this table: no rule, it must stay where it is"
tags: [extra-object]
