id: toys-car-basket-7
category: single
tags: [toys-car-basket]
scene: ../scenes/toys.yaml
instruction: the red one belongs in the basket
expect:
- all:
  - ['on', toy_car, basket]
