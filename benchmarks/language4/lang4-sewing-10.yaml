id: lang4-sewing-10
scene: scenes/sewing_table.yaml
instruction: "put anything sharp in the sewing box"
expect:
  - all: [["on", "scissors", "sewing_box"], ["on", "seam_ripper", "sewing_box"]]
why: "sharp things here: the shears and the seam ripper (the pincushion and thimble are not)"
category: category
tags: [category, sharp, container]
