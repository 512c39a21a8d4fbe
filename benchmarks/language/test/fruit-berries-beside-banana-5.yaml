id: fruit-berries-beside-banana-5
category: single
tags: [fruit-berries-beside-banana]
scene: ../scenes/fruit.yaml
instruction: place the strawberry alongside the banana
expect:
- all:
  - [beside, strawberry, banana]
