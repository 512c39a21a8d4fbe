id: toys-doll-front-teddy-5
category: single
tags: [toys-doll-front-teddy]
scene: ../scenes/toys.yaml
instruction: the doll should end up in front of the teddy
expect:
- all:
  - [in_front_of, doll, teddy]
