id: fruit-berries-beside-banana-4
category: single
tags: [fruit-berries-beside-banana]
scene: ../scenes/fruit.yaml
instruction: set the berry down by the banana
expect:
- all:
  - [beside, strawberry, banana]
