id: toys-doll-basket-then-ball-there-1
category: sequential
tags: [toys-doll-basket-then-ball-there]
scene: ../scenes/toys.yaml
instruction: put the doll in the basket and after that put the ball in there
expect:
- all:
  - ['on', doll, basket]
- all:
  - ['on', ball, basket]
