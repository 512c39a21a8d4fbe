id: lang2-sewing-13
scene: scenes/sewing_corner.yaml
instruction: "First put the white spool in the button tin, after that the black one as well, and finally put the tape measure next to the tin."
expect:
  - all: [["on", spool_1, button_tin]]
  - all: [["on", spool_3, button_tin], ["on", spool_1, button_tin]]
  - all: [[beside, tape_measure, button_tin]]
category: sequence
tags: [neutral, sewing_corner]
