id: fruit-all-but-banana-near-bowl-4
category: multiple
tags: [fruit-all-but-banana-near-bowl]
scene: ../scenes/fruit.yaml
instruction: bring all of the fruit apart from the banana near the bowl
expect:
- all:
  - [near, apple, bowl]
  - [near, pear, bowl]
  - [near, lime, bowl]
  - [near, strawberry, bowl]
  - [near, plum, bowl]
