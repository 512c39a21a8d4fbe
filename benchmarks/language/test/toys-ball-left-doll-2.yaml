id: toys-ball-left-doll-2
category: single
tags: [toys-ball-left-doll]
scene: ../scenes/toys.yaml
instruction: the blue ball should be on the left of the doll
expect:
- all:
  - [left_of, ball, doll]
