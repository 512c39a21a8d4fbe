id: coffee-restore-1
category: restore
scene: scenes/coffee_messy_1.yaml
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
      - [in_front_of, controller, tray]
      - [left_of, bowl, tray]
why: in the most recent memory (2026-12-20) the candle stands on the book, in older ones on the tray
tags: [coffee_table, most-recent, older-memory-differs]
