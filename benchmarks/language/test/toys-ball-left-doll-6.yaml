id: toys-ball-left-doll-6
category: single
tags: [toys-ball-left-doll]
scene: ../scenes/toys.yaml
instruction: the blue one goes to the left of the doll
expect:
- all:
  - [left_of, ball, doll]
