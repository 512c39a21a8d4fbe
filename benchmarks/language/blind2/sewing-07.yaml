id: lang2-sewing-07
scene: scenes/sewing_corner.yaml
instruction: "Put the smallest ball of yarn in the button tin."
expect:
  - all: [["on", yarn_ball_2, button_tin]]
category: comparison
why: "blue ball 6.5 cm, cream 8 cm, red 9 cm"
tags: [neutral, sewing_corner]
