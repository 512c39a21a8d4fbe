id: toys-car-behind-ball-7
category: single
tags: [toys-car-behind-ball]
scene: ../scenes/toys.yaml
instruction: would you mind parking the car behind the ball
expect:
- all:
  - [behind, toy_car, ball]
