id: toys-little-block-beside-big-3
category: single
tags: [toys-little-block-beside-big]
scene: ../scenes/toys.yaml
instruction: move the green block next to the yellow block
expect:
- all:
  - [beside, block_1, block_2]
