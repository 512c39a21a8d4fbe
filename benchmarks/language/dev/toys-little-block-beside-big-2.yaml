id: toys-little-block-beside-big-2
category: single
tags: [toys-little-block-beside-big]
scene: ../scenes/toys.yaml
instruction: the small block should be beside the large block
expect:
- all:
  - [beside, block_1, block_2]
