id: toys-teddy-basket-3
category: single
tags: [toys-teddy-basket]
scene: ../scenes/toys.yaml
instruction: could you put the bear into the basket
expect:
- all:
  - ['on', teddy, basket]
