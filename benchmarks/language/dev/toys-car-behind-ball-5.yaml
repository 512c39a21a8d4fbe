id: toys-car-behind-ball-5
category: single
tags: [toys-car-behind-ball]
scene: ../scenes/toys.yaml
instruction: place the car at the back of the ball please
expect:
- all:
  - [behind, toy_car, ball]
