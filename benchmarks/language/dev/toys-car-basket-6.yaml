id: toys-car-basket-6
category: single
tags: [toys-car-basket]
scene: ../scenes/toys.yaml
instruction: I want the car in the basket please
expect:
- all:
  - ['on', toy_car, basket]
