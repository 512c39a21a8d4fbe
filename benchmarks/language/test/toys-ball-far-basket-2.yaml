id: toys-ball-far-basket-2
category: single
tags: [toys-ball-far-basket]
scene: ../scenes/toys.yaml
instruction: the ball should be far from the basket
expect:
- all:
  - [far_from, ball, basket]
