id: bathroom-sponge-left-then-front-3
category: sequential
tags: [bathroom-sponge-left-then-front]
scene: ../scenes/bathroom.yaml
instruction: place the yellow sponge on the left side of the bottle; once that's done,
  put it in front of the bottle
expect:
- all:
  - [left_of, sponge, bottle]
- all:
  - [in_front_of, sponge, bottle]
