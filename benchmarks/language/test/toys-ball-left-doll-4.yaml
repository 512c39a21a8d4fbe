id: toys-ball-left-doll-4
category: single
tags: [toys-ball-left-doll]
scene: ../scenes/toys.yaml
instruction: can you put the ball left of the doll
expect:
- all:
  - [left_of, ball, doll]
