id: coffee-unseen-2
category: unseen
scene: scenes/coffee_messy_2.yaml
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
why: 'the white remote is new: it goes in the tray with the other remotes; the candle moves to the book as last time'
tags: [coffee_table, new-object]
