id: coffee-unseen-1
category: unseen
scene: scenes/coffee_messy_2.yaml
memory:
  - scenes/coffee_mem_1.yaml
  - scenes/coffee_mem_2.yaml
  - scenes/coffee_mem_3.yaml
today: 2026-12-21
instruction: put the white remote away
expect:
  - all:
      - ["on", remote_3, tray]
why: the white remote was never seen; remotes always go in the tray
tags: [coffee_table, new-object]
