id: toys-doll-basket-then-ball-there-2
category: sequential
tags: [toys-doll-basket-then-ball-there]
scene: ../scenes/toys.yaml
instruction: first the doll goes in the basket, then the ball as well
expect:
- all:
  - ['on', doll, basket]
- all:
  - ['on', ball, basket]
