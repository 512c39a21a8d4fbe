id: lang4-sewing-08
scene: scenes/sewing_table.yaml
instruction: "gather all the spools together"
expect:
  - all: [["together", "spool_1", "spool_2", "spool_3"]]
category: gather
tags: [gather, plural]
