id: bathroom-sponge-left-then-front-4
category: sequential
tags: [bathroom-sponge-left-then-front]
scene: ../scenes/bathroom.yaml
instruction: put the sponge left of the bottle and then in front of the bottle
expect:
- all:
  - [left_of, sponge, bottle]
- all:
  - [in_front_of, sponge, bottle]
