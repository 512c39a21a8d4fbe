id: fruit-apple-beside-pear-lime-near-strawberry-5
category: multiple
tags: [fruit-apple-beside-pear-lime-near-strawberry]
scene: ../scenes/fruit.yaml
instruction: apple next to the pear and lime near the strawberry
expect:
- all:
  - [beside, apple, pear]
  - [near, lime, strawberry]
