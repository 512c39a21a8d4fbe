id: toys-ball-far-basket-5
category: single
tags: [toys-ball-far-basket]
scene: ../scenes/toys.yaml
instruction: roll the ball far from the basket
expect:
- all:
  - [far_from, ball, basket]
