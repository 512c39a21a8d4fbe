id: toys-car-behind-ball-3
category: single
tags: [toys-car-behind-ball]
scene: ../scenes/toys.yaml
instruction: can you push the little red car to the back of the ball
expect:
- all:
  - [behind, toy_car, ball]
