id: toys-doll-front-teddy-1
category: single
tags: [toys-doll-front-teddy]
scene: ../scenes/toys.yaml
instruction: put the pink one in front of the teddy bear
expect:
- all:
  - [in_front_of, doll, teddy]
