id: lang2-sewing-01
scene: scenes/sewing_corner.yaml
instruction: "Please you put the scissor into basket."
expect:
  - all: [["on", scissors, basket]]
category: plain
tags: [non-native, sewing_corner]
