id: fruit-apple-front-pear-1
category: single
tags: [fruit-apple-front-pear]
scene: ../scenes/fruit.yaml
instruction: put the apple in front of the pear
expect:
- all:
  - [in_front_of, apple, pear]
