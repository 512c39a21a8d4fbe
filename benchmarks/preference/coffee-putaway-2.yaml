id: coffee-putaway-2
category: put-away
scene: scenes/coffee_messy_1.yaml
memory:
  - scenes/coffee_mem_1.yaml
  - scenes/coffee_mem_2.yaml
  - scenes/coffee_mem_3.yaml
today: 2026-12-21
instruction: put the candle back
expect:
  - all:
      - ["on", candle, book]
why: 'the most recent memory has the candle on the book (older ones: on the tray)'
tags: [coffee_table, most-recent, older-memory-differs]
