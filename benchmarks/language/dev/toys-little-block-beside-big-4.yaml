id: toys-little-block-beside-big-4
category: single
tags: [toys-little-block-beside-big]
scene: ../scenes/toys.yaml
instruction: place the tiny block by the big one
expect:
- all:
  - [beside, block_1, block_2]
