id: toys-doll-basket-then-ball-there-4
category: sequential
tags: [toys-doll-basket-then-ball-there]
scene: ../scenes/toys.yaml
instruction: pop the doll in the basket, and then the ball too
expect:
- all:
  - ['on', doll, basket]
- all:
  - ['on', ball, basket]
