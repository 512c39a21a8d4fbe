id: fruit-berries-beside-banana-6
category: single
tags: [fruit-berries-beside-banana]
scene: ../scenes/fruit.yaml
instruction: would you mind putting the berries beside the banana
expect:
- all:
  - [beside, strawberry, banana]
