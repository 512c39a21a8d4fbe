id: lang2-sewing-05
scene: scenes/sewing_corner.yaml
instruction: "put the ball of yarn that's the most to the right next to the button tin"
expect:
  - all: [[beside, yarn_ball_2, button_tin]]
category: position-ref
why: "rightmost ball of yarn is the blue one"
tags: [child, sewing_corner]
