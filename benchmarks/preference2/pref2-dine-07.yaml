id: pref2-dine-07
category: like-named
scene: scenes/dining_now_1.yaml
memory: [scenes/dining_2026-12-13.yaml, scenes/dining_date_night.yaml, scenes/dining_2026-12-20.yaml]
today: 2026-12-21
instruction: lay it like on 2026-12-13
expect:
  - all:
      - [left_of, fork, plate]
      - [left_of, napkin, fork]
      - [right_of, knife, plate]
      - [right_of, spoon, knife]
      - [behind, water_glass, knife]
      - [behind, salt_shaker, plate]
      - [behind, pepper_shaker, plate]
      - [together, salt_shaker, pepper_shaker]
may_move: []
tags: [date]
