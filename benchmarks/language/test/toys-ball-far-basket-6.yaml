id: toys-ball-far-basket-6
category: single
tags: [toys-ball-far-basket]
scene: ../scenes/toys.yaml
instruction: could you move the ball far away from the basket
expect:
- all:
  - [far_from, ball, basket]
