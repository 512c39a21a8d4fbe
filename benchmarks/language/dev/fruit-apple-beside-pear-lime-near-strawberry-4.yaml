id: fruit-apple-beside-pear-lime-near-strawberry-4
category: multiple
tags: [fruit-apple-beside-pear-lime-near-strawberry]
scene: ../scenes/fruit.yaml
instruction: place the apple by the pear and the lime close to the strawberry, please
expect:
- all:
  - [beside, apple, pear]
  - [near, lime, strawberry]
