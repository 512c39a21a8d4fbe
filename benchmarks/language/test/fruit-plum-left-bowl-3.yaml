id: fruit-plum-left-bowl-3
category: single
tags: [fruit-plum-left-bowl]
scene: ../scenes/fruit.yaml
instruction: could you move the plum to the left of the bowl
expect:
- all:
  - [left_of, plum, bowl]
