id: toys-doll-front-teddy-3
category: single
tags: [toys-doll-front-teddy]
scene: ../scenes/toys.yaml
instruction: could you move the doll in front of the bear
expect:
- all:
  - [in_front_of, doll, teddy]
