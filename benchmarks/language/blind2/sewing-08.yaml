id: lang2-sewing-08
scene: scenes/sewing_corner.yaml
instruction: "Black spool, put it beside the white spool please."
expect:
  - all: [[beside, spool_3, spool_1]]
category: colour
tags: [non-native, sewing_corner]
