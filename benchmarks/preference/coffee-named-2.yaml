id: coffee-named-2
category: like-named
scene: scenes/coffee_messy_1.yaml
memory:
  - scenes/coffee_mem_1.yaml
  - scenes/coffee_mem_2.yaml
  - scenes/coffee_mem_3.yaml
today: 2026-12-21
instruction: make it like on the 18th
expect:
  - all:
      - ["on", remote, tray]
      - ["on", glasses_case, book]
      - ["on", candle, tray]
      - [in_front_of, controller, tray]
      - [left_of, bowl, tray]
why: '2026-12-18: the candle on the tray, unlike the newer memory'
tags: [coffee_table, date-word]
