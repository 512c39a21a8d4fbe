id: toys-doll-basket-then-ball-too-2
category: sequential
tags: [toys-doll-basket-then-ball-too]
scene: ../scenes/toys.yaml
instruction: first the doll goes in the basket, then the ball as well
expect:
- all:
  - ['on', doll, basket]
- all:
  - ['on', ball, basket]
  - ['on', doll, basket]
