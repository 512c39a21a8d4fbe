id: toys-car-behind-ball-4
category: single
tags: [toys-car-behind-ball]
scene: ../scenes/toys.yaml
instruction: the toy car goes behind the blue ball
expect:
- all:
  - [behind, toy_car, ball]
