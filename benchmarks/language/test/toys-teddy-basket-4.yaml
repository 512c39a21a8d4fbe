id: toys-teddy-basket-4
category: single
tags: [toys-teddy-basket]
scene: ../scenes/toys.yaml
instruction: would you mind popping the teddy in the basket
expect:
- all:
  - ['on', teddy, basket]
