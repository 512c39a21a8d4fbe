id: fruit-apple-front-pear-6
category: single
tags: [fruit-apple-front-pear]
scene: ../scenes/fruit.yaml
instruction: the apple goes in front of the pear please
expect:
- all:
  - [in_front_of, apple, pear]
