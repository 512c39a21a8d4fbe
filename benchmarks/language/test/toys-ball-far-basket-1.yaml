id: toys-ball-far-basket-1
category: single
tags: [toys-ball-far-basket]
scene: ../scenes/toys.yaml
instruction: move the ball far away from the basket
expect:
- all:
  - [far_from, ball, basket]
