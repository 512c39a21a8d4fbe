id: fruit-apple-front-pear-2
category: single
tags: [fruit-apple-front-pear]
scene: ../scenes/fruit.yaml
instruction: the apple should sit in front of the pear
expect:
- all:
  - [in_front_of, apple, pear]
