id: toys-doll-front-teddy-6
category: single
tags: [toys-doll-front-teddy]
scene: ../scenes/toys.yaml
instruction: I want the pink doll in front of the teddy, please
expect:
- all:
  - [in_front_of, doll, teddy]
