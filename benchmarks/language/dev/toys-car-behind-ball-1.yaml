id: toys-car-behind-ball-1
category: single
tags: [toys-car-behind-ball]
scene: ../scenes/toys.yaml
instruction: put the toy car behind the ball
expect:
- all:
  - [behind, toy_car, ball]
