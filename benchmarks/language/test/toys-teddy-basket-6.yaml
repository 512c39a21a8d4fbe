id: toys-teddy-basket-6
category: single
tags: [toys-teddy-basket]
scene: ../scenes/toys.yaml
instruction: I'd like the teddy bear inside the basket
expect:
- all:
  - ['on', teddy, basket]
