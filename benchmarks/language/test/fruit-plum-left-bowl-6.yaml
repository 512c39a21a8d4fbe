id: fruit-plum-left-bowl-6
category: single
tags: [fruit-plum-left-bowl]
scene: ../scenes/fruit.yaml
instruction: the plum should be on the left-hand side of the bowl
expect:
- all:
  - [left_of, plum, bowl]
