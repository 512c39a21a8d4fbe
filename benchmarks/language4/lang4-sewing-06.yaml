id: lang4-sewing-06
scene: scenes/sewing_table.yaml
instruction: "keep the scissors away from the pincushion"
expect:
  - all: [["far_from", "scissors", "pincushion"]]
category: keep-away
tags: [keep-away]
