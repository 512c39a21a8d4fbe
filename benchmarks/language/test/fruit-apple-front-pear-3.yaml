id: fruit-apple-front-pear-3
category: single
tags: [fruit-apple-front-pear]
scene: ../scenes/fruit.yaml
instruction: move the apple to the front of the pear
expect:
- all:
  - [in_front_of, apple, pear]
