id: toys-teddy-basket-5
category: single
tags: [toys-teddy-basket]
scene: ../scenes/toys.yaml
instruction: the brown teddy should end up in the basket
expect:
- all:
  - ['on', teddy, basket]
