id: coffee-partial-1
category: partial
scene: scenes/coffee_messy_4.yaml
memory:
  - scenes/coffee_mem_1.yaml
  - scenes/coffee_mem_2.yaml
  - scenes/coffee_mem_3.yaml
today: 2026-12-21
instruction: tidy up the coffee table
expect:
  - all:
      - ["on", remote, tray]
      - ["on", glasses_case, book]
      - ["on", candle, book]
      - [left_of, bowl, tray]
may_move: []
why: controller and soundbar remote are gone; the headphones were never seen and stay
tags: [coffee_table, missing-object, unknown-object]
