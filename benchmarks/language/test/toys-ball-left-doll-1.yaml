id: toys-ball-left-doll-1
category: single
tags: [toys-ball-left-doll]
scene: ../scenes/toys.yaml
instruction: roll the ball to the left of the doll
expect:
- all:
  - [left_of, ball, doll]
