id: fruit-all-but-banana-near-bowl-6
category: multiple
tags: [fruit-all-but-banana-near-bowl]
scene: ../scenes/fruit.yaml
instruction: put everything except the banana near the bowl
expect:
- all:
  - [near, apple, bowl]
  - [near, pear, bowl]
  - [near, lime, bowl]
  - [near, strawberry, bowl]
  - [near, plum, bowl]
