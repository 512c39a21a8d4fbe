id: toys-car-behind-ball-2
category: single
tags: [toys-car-behind-ball]
scene: ../scenes/toys.yaml
instruction: the car should end up behind the ball
expect:
- all:
  - [behind, toy_car, ball]
