id: lang4-sewing-12
scene: scenes/sewing_table.yaml
instruction: "Please, the blue spool you put it right side of the white spool."
expect:
  - all: [["right_of", "spool_2", "spool_3"]]
category: placement
tags: [non-native, colour]
