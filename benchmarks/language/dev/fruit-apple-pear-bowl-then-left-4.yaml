id: fruit-apple-pear-bowl-then-left-4
category: sequential
tags: [fruit-apple-pear-bowl-then-left]
scene: ../scenes/fruit.yaml
instruction: put both the apple and the pear inside the bowl and then shift them to
  the left of it
expect:
- all:
  - ['on', apple, bowl]
  - ['on', pear, bowl]
- all:
  - [left_of, apple, bowl]
  - [left_of, pear, bowl]
