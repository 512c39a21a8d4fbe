id: fruit-all-but-banana-near-bowl-3
category: multiple
tags: [fruit-all-but-banana-near-bowl]
scene: ../scenes/fruit.yaml
instruction: everything but the banana should be near the bowl
expect:
- all:
  - [near, apple, bowl]
  - [near, pear, bowl]
  - [near, lime, bowl]
  - [near, strawberry, bowl]
  - [near, plum, bowl]
