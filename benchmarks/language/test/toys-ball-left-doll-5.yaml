id: toys-ball-left-doll-5
category: single
tags: [toys-ball-left-doll]
scene: ../scenes/toys.yaml
instruction: I'd like the ball to the left of the doll, thanks
expect:
- all:
  - [left_of, ball, doll]
