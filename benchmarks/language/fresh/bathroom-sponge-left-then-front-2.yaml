id: bathroom-sponge-left-then-front-2
category: sequential
tags: [bathroom-sponge-left-then-front]
scene: ../scenes/bathroom.yaml
instruction: first the sponge goes left of the bottle, and after that in front of
  it
expect:
- all:
  - [left_of, sponge, bottle]
- all:
  - [in_front_of, sponge, bottle]
