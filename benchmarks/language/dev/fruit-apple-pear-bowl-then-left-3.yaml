id: fruit-apple-pear-bowl-then-left-3
category: sequential
tags: [fruit-apple-pear-bowl-then-left]
scene: ../scenes/fruit.yaml
instruction: the apple and pear go in the bowl; after that, move them left of the
  bowl
expect:
- all:
  - ['on', apple, bowl]
  - ['on', pear, bowl]
- all:
  - [left_of, apple, bowl]
  - [left_of, pear, bowl]
