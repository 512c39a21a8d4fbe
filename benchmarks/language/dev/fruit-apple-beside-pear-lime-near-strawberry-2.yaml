id: fruit-apple-beside-pear-lime-near-strawberry-2
category: multiple
tags: [fruit-apple-beside-pear-lime-near-strawberry]
scene: ../scenes/fruit.yaml
instruction: the apple goes beside the pear, and the lime close to the strawberry
expect:
- all:
  - [beside, apple, pear]
  - [near, lime, strawberry]
