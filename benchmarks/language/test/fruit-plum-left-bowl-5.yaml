id: fruit-plum-left-bowl-5
category: single
tags: [fruit-plum-left-bowl]
scene: ../scenes/fruit.yaml
instruction: shift the purple plum over to the left of the bowl
expect:
- all:
  - [left_of, plum, bowl]
