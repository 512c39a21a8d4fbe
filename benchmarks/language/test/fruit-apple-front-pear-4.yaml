id: fruit-apple-front-pear-4
category: single
tags: [fruit-apple-front-pear]
scene: ../scenes/fruit.yaml
instruction: place the apple just in front of the pear
expect:
- all:
  - [in_front_of, apple, pear]
