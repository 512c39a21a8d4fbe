id: toys-car-basket-2
category: single
tags: [toys-car-basket]
scene: ../scenes/toys.yaml
instruction: pop the car into the basket
expect:
- all:
  - ['on', toy_car, basket]
