id: pref2-dine-05
category: put-away
scene: scenes/dining_now_1.yaml
memory: [scenes/dining_2026-12-13.yaml, scenes/dining_date_night.yaml, scenes/dining_2026-12-20.yaml]
today: 2026-12-21
instruction: salt and pepper back where they live
expect:
  - all:
      - [behind, salt_shaker, plate]
      - [behind, pepper_shaker, plate]
      - [together, salt_shaker, pepper_shaker]
may_move: []
why: "date night put them left of a candle, the latest (12-20) behind the plate"
tags: [latest-wins]
