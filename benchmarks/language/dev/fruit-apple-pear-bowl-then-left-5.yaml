id: fruit-apple-pear-bowl-then-left-5
category: sequential
tags: [fruit-apple-pear-bowl-then-left]
scene: ../scenes/fruit.yaml
instruction: place the apple and the pear in the bowl. once that's done, move them
  to the left of the bowl
expect:
- all:
  - ['on', apple, bowl]
  - ['on', pear, bowl]
- all:
  - [left_of, apple, bowl]
  - [left_of, pear, bowl]
