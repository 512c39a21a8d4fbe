id: fruit-apple-beside-pear-lime-near-strawberry-1
category: multiple
tags: [fruit-apple-beside-pear-lime-near-strawberry]
scene: ../scenes/fruit.yaml
instruction: put the apple next to the pear and the lime near the strawberry
expect:
- all:
  - [beside, apple, pear]
  - [near, lime, strawberry]
