id: toys-car-basket-4
category: single
tags: [toys-car-basket]
scene: ../scenes/toys.yaml
instruction: can you put the little car inside the basket
expect:
- all:
  - ['on', toy_car, basket]
