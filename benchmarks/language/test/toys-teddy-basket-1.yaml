id: toys-teddy-basket-1
category: single
tags: [toys-teddy-basket]
scene: ../scenes/toys.yaml
instruction: put the teddy in the basket
expect:
- all:
  - ['on', teddy, basket]
