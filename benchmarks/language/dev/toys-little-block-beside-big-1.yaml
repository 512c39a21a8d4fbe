id: toys-little-block-beside-big-1
category: single
tags: [toys-little-block-beside-big]
scene: ../scenes/toys.yaml
instruction: put the little block next to the big block
expect:
- all:
  - [beside, block_1, block_2]
