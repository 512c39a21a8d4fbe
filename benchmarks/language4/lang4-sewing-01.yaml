id: lang4-sewing-01
scene: scenes/sewing_table.yaml
instruction: "put the spool between the scissors and the pincushion into the sewing box"
expect:
  - all: [["on", "spool_1", "sewing_box"]]
why: "only the yellow spool lies between the shears and the pincushion; the blue and white ones are beyond the pincushion"
category: reference
tags: [between-reference, container]
