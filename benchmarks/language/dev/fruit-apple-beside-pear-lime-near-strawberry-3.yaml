id: fruit-apple-beside-pear-lime-near-strawberry-3
category: multiple
tags: [fruit-apple-beside-pear-lime-near-strawberry]
scene: ../scenes/fruit.yaml
instruction: I want the red apple beside the pear and the lime near the strawberry
expect:
- all:
  - [beside, apple, pear]
  - [near, lime, strawberry]
