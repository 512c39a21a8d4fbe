id: toys-car-basket-1
category: single
tags: [toys-car-basket]
scene: ../scenes/toys.yaml
instruction: put the toy car in the basket
expect:
- all:
  - ['on', toy_car, basket]
