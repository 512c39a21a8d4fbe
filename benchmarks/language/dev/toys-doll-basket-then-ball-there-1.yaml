id: toys-doll-basket-then-ball-there-1
category: sequential
tags: [toys-doll-basket-then-ball-there]
scene: ../scenes/toys.yaml
instruction: put the doll in the basket, then put the ball there too
expect:
- all:
  - ['on', doll, basket]
- all:
  - ['on', ball, basket]
