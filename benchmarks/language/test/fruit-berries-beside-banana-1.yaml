id: fruit-berries-beside-banana-1
category: single
tags: [fruit-berries-beside-banana]
scene: ../scenes/fruit.yaml
instruction: put the berries next to the banana
expect:
- all:
  - [beside, strawberry, banana]
