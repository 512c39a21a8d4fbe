id: lang2-sewing-06
scene: scenes/sewing_corner.yaml
instruction: "Would you be so kind as to put the pincushion in the smaller container, please?"
expect:
  - all: [["on", pincushion, button_tin]]
category: comparison
why: "the two containers are the knitting basket and the button tin"
tags: [very-polite, sewing_corner]
