id: toys-car-basket-3
category: single
tags: [toys-car-basket]
scene: ../scenes/toys.yaml
instruction: the red car goes in the basket
expect:
- all:
  - ['on', toy_car, basket]
