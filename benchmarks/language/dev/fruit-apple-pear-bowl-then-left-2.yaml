id: fruit-apple-pear-bowl-then-left-2
category: sequential
tags: [fruit-apple-pear-bowl-then-left]
scene: ../scenes/fruit.yaml
instruction: first put the pear and the apple into the bowl, then put them on the
  left side of the bowl
expect:
- all:
  - ['on', apple, bowl]
  - ['on', pear, bowl]
- all:
  - [left_of, apple, bowl]
  - [left_of, pear, bowl]
