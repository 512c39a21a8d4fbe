id: fruit-plum-left-bowl-1
category: single
tags: [fruit-plum-left-bowl]
scene: ../scenes/fruit.yaml
instruction: put the purple one to the left of the bowl
expect:
- all:
  - [left_of, plum, bowl]
