id: toys-teddy-basket-2
category: single
tags: [toys-teddy-basket]
scene: ../scenes/toys.yaml
instruction: the teddy bear belongs in the basket
expect:
- all:
  - ['on', teddy, basket]
