id: toys-ball-far-basket-3
category: single
tags: [toys-ball-far-basket]
scene: ../scenes/toys.yaml
instruction: keep the ball away from the basket
expect:
- all:
  - [far_from, ball, basket]
