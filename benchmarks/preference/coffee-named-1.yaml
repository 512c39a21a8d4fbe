id: coffee-named-1
category: like-named
scene: scenes/coffee_messy_1.yaml
memory:
  - scenes/coffee_mem_1.yaml
  - scenes/coffee_mem_2.yaml
  - scenes/coffee_mem_3.yaml
today: 2026-12-21
instruction: movie night setup please
expect:
  - all:
      - ["on", remote, tray]
      - ["on", glasses_case, book]
      - ["on", candle, tray]
      - [in_front_of, bowl, tray]
      - [right_of, controller, bowl]
why: 'movie night: the bowl in front of the tray, controller right of the bowl'
tags: [coffee_table, name]
