id: toys-doll-basket-then-ball-too-3
category: sequential
tags: [toys-doll-basket-then-ball-too]
scene: ../scenes/toys.yaml
instruction: pop the doll in the basket, and then the ball too
expect:
- all:
  - ['on', doll, basket]
- all:
  - ['on', ball, basket]
  - ['on', doll, basket]
