id: toys-doll-basket-then-ball-there-6
category: sequential
tags: [toys-doll-basket-then-ball-there]
scene: ../scenes/toys.yaml
instruction: the doll goes into the basket. then put the ball there as well
expect:
- all:
  - ['on', doll, basket]
- all:
  - ['on', ball, basket]
