id: toys-doll-basket-then-ball-too-1
category: sequential
tags: [toys-doll-basket-then-ball-too]
scene: ../scenes/toys.yaml
instruction: put the doll in the basket, then put the ball there too
expect:
- all:
  - ['on', doll, basket]
- all:
  - ['on', ball, basket]
  - ['on', doll, basket]
