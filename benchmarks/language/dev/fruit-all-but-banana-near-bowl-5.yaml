id: fruit-all-but-banana-near-bowl-5
category: multiple
tags: [fruit-all-but-banana-near-bowl]
scene: ../scenes/fruit.yaml
instruction: put all fruits other than the banana close to the bowl
expect:
- all:
  - [near, apple, bowl]
  - [near, pear, bowl]
  - [near, lime, bowl]
  - [near, strawberry, bowl]
  - [near, plum, bowl]
