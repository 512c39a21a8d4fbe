id: lang4-sewing-13
scene: scenes/sewing_table.yaml
instruction: "line the spools up from left to right in this order: white, blue, yellow"
expect:
  - all: [["left_of", "spool_3", "spool_2"], ["left_of", "spool_2", "spool_1"]]
category: line-up
tags: [order, colour, plural]
