id: lang4-sewing-05
scene: scenes/sewing_table.yaml
instruction: "the middle spool - put it on the pink fabric"
expect:
  - all: [["on", "spool_2", "fabric_1"]]
category: reference
tags: [position-reference, middle, pronoun, colour]
