id: toys-car-behind-ball-6
category: single
tags: [toys-car-behind-ball]
scene: ../scenes/toys.yaml
instruction: I'd like the toy car behind the ball
expect:
- all:
  - [behind, toy_car, ball]
