id: toys-ball-left-doll-3
category: single
tags: [toys-ball-left-doll]
scene: ../scenes/toys.yaml
instruction: put the ball on the left hand side of the doll
expect:
- all:
  - [left_of, ball, doll]
