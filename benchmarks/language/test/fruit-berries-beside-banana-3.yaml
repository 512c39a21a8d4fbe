id: fruit-berries-beside-banana-3
category: single
tags: [fruit-berries-beside-banana]
scene: ../scenes/fruit.yaml
instruction: move the strawberry next to the banana please
expect:
- all:
  - [beside, strawberry, banana]
