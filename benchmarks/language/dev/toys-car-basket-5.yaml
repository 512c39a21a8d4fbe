id: toys-car-basket-5
category: single
tags: [toys-car-basket]
scene: ../scenes/toys.yaml
instruction: toss the toy car into the basket
expect:
- all:
  - ['on', toy_car, basket]
