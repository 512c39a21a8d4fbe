id: craft-01
scene: scenes/craft_table.yaml
category: plain
instruction: "put the tape measure in the sewing tin"
expect:
  - all: [["on", tape_measure, sewing_tin]]
tags: [multi-word]
