id: coffee-restore-2
category: restore
scene: scenes/coffee_messy_5.yaml
memory:
  - scenes/coffee_mem_1.yaml
  - scenes/coffee_mem_2.yaml
  - scenes/coffee_mem_3.yaml
today: 2026-12-21
instruction: put everything back
expect:
  - all:
      - ["on", remote, tray]
      - ["on", glasses_case, book]
      - ["on", candle, book]
      - [in_front_of, controller, tray]
      - [left_of, bowl, tray]
why: the bowl sits in the tray and must come out; the candle goes on the book as last time
tags: [coffee_table, most-recent, wrong-container]
