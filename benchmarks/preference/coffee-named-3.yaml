id: coffee-named-3
category: like-named
scene: scenes/coffee_messy_5.yaml
memory:
  - scenes/coffee_mem_1.yaml
  - scenes/coffee_mem_2.yaml
  - scenes/coffee_mem_3.yaml
today: 2026-12-21
instruction: like last time
expect:
  - all:
      - ["on", remote, tray]
      - ["on", glasses_case, book]
      - ["on", candle, book]
      - [in_front_of, controller, tray]
      - [left_of, bowl, tray]
tags: [coffee_table, last-time]
