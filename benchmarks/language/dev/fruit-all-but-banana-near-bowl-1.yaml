id: fruit-all-but-banana-near-bowl-1
category: multiple
tags: [fruit-all-but-banana-near-bowl]
scene: ../scenes/fruit.yaml
instruction: move all the fruit except the banana close to the bowl
expect:
- all:
  - [near, apple, bowl]
  - [near, pear, bowl]
  - [near, lime, bowl]
  - [near, strawberry, bowl]
  - [near, plum, bowl]
