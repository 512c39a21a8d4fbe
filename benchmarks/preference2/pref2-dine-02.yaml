id: pref2-dine-02
category: restore
scene: scenes/dining_now_1.yaml
memory: [scenes/dining_2026-12-13.yaml]
today: 2026-12-21
instruction: reset my place setting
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
why: "only the 12-13 memory: napkin left of the fork, fork left of the plate"
