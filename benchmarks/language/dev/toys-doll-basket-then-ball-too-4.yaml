id: toys-doll-basket-then-ball-too-4
category: sequential
tags: [toys-doll-basket-then-ball-too]
scene: ../scenes/toys.yaml
instruction: the doll goes into the basket. then put the ball there as well
expect:
- all:
  - ['on', doll, basket]
- all:
  - ['on', ball, basket]
  - ['on', doll, basket]
