id: pref2-dine-06
category: like-named
scene: scenes/dining_now_2.yaml
memory: [scenes/dining_2026-12-13.yaml, scenes/dining_date_night.yaml, scenes/dining_2026-12-20.yaml]
today: 2026-12-21
instruction: set it up like for date night
expect:
  - all:
      - ["on", napkin, plate]
      - [left_of, fork, plate]
      - [right_of, knife, plate]
      - [behind, water_glass, knife]
      - [right_of, wine_glass, water_glass]
      - [behind, candle, plate]
      - [together, salt_shaker, pepper_shaker]
      - [left_of, salt_shaker, candle]
      - [left_of, pepper_shaker, candle]
may_move: []
why: "named memory 'date night'; no spoon on the table today, so its rule is dropped"
tags: [named, missing-objects]
