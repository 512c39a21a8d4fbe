id: lang2-sewing-12
scene: scenes/sewing_corner.yaml
instruction: "Put the red ball of yarn on the fabric. Then put the pincushion next to it."
expect:
  - all: [["on", yarn_ball_1, fabric]]
  - all: [[beside, pincushion, yarn_ball_1]]
category: pronoun
why: "'it' is the red ball of yarn (the pincushion is red too, but it is the thing being moved)"
tags: [neutral, sewing_corner]
