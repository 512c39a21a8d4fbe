id: toys-doll-front-teddy-4
category: single
tags: [toys-doll-front-teddy]
scene: ../scenes/toys.yaml
instruction: place the doll at the front of the teddy bear
expect:
- all:
  - [in_front_of, doll, teddy]
