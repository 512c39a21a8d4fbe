id: coffee-putaway-1
category: put-away
scene: scenes/coffee_messy_1.yaml
memory:
  - scenes/coffee_mem_1.yaml
  - scenes/coffee_mem_2.yaml
  - scenes/coffee_mem_3.yaml
today: 2026-12-21
instruction: put the remotes away
expect:
  - all:
      - ["on", remote, tray]
why: the controller lies in the tray but leaves room; it is not a remote and stays
tags: [coffee_table, label-plural]
