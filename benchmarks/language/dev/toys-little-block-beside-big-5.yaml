id: toys-little-block-beside-big-5
category: single
tags: [toys-little-block-beside-big]
scene: ../scenes/toys.yaml
instruction: the smaller block goes next to the bigger block
expect:
- all:
  - [beside, block_1, block_2]
