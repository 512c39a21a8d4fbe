id: fruit-apple-front-pear-5
category: single
tags: [fruit-apple-front-pear]
scene: ../scenes/fruit.yaml
instruction: could you put the red apple in front of the pear
expect:
- all:
  - [in_front_of, apple, pear]
