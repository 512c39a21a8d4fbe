id: fruit-plum-left-bowl-4
category: single
tags: [fruit-plum-left-bowl]
scene: ../scenes/fruit.yaml
instruction: I'd like the plum left of the bowl
expect:
- all:
  - [left_of, plum, bowl]
