id: toys-ball-far-basket-4
category: single
tags: [toys-ball-far-basket]
scene: ../scenes/toys.yaml
instruction: put the blue ball a long way from the basket
expect:
- all:
  - [far_from, ball, basket]
