id: coffee-norule-2
category: no-rule
scene: scenes/coffee_messy_6.yaml
memory:
  - scenes/coffee_mem_1.yaml
  - scenes/coffee_mem_2.yaml
  - scenes/coffee_mem_3.yaml
today: 2026-12-21
instruction: put everything back where it goes
expect:
  - all:
      - ["on", remote, tray]
      - ["on", glasses_case, book]
      - ["on", candle, book]
      - [in_front_of, controller, tray]
      - [left_of, bowl, tray]
may_move: []
why: a wallet (no rule) lies in the tray and stays; both remotes still fit in the tray around it
tags: [coffee_table, unknown-object, crowded-container]
