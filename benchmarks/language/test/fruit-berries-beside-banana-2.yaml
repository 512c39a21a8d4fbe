id: fruit-berries-beside-banana-2
category: single
tags: [fruit-berries-beside-banana]
scene: ../scenes/fruit.yaml
instruction: the strawberry should be beside the banana
expect:
- all:
  - [beside, strawberry, banana]
