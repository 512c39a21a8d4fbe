id: pref2-dine-04
category: put-away
scene: scenes/dining_now_1.yaml
memory: [scenes/dining_2026-12-13.yaml, scenes/dining_date_night.yaml, scenes/dining_2026-12-20.yaml]
today: 2026-12-21
instruction: knife and spoon where they go
expect:
  - all:
      - [right_of, knife, plate]
      - [right_of, spoon, knife]
may_move: []
