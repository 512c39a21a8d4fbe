id: fruit-plum-left-bowl-2
category: single
tags: [fruit-plum-left-bowl]
scene: ../scenes/fruit.yaml
instruction: the purple fruit goes on the left side of the bowl
expect:
- all:
  - [left_of, plum, bowl]
