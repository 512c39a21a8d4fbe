id: toys-doll-basket-then-ball-there-2
category: sequential
tags: [toys-doll-basket-then-ball-there]
scene: ../scenes/toys.yaml
instruction: put the pink doll in the basket, then the blue ball in the basket
expect:
- all:
  - ['on', doll, basket]
- all:
  - ['on', ball, basket]
