id: lang2-sewing-09
scene: scenes/sewing_corner.yaml
instruction: "Put the green spools in the button tin."
expect:
  - all: [["on", spool_2, button_tin], ["on", spool_4, button_tin]]
category: colour
tags: [neutral, sewing_corner]
