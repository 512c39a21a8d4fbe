id: bathroom-sponge-left-then-front-1
category: sequential
tags: [bathroom-sponge-left-then-front]
scene: ../scenes/bathroom.yaml
instruction: put the sponge to the left of the bottle, then move it in front of the
  bottle
expect:
- all:
  - [left_of, sponge, bottle]
- all:
  - [in_front_of, sponge, bottle]
