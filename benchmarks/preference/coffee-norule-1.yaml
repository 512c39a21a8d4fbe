id: coffee-norule-1
category: no-rule
scene: scenes/coffee_messy_3.yaml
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
may_move: []
why: 'the wallet is in no memory and has no rule: it stays where it is'
tags: [coffee_table, unknown-object]
