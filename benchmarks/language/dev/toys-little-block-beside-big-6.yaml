id: toys-little-block-beside-big-6
category: single
tags: [toys-little-block-beside-big]
scene: ../scenes/toys.yaml
instruction: could you put the small green block beside the big yellow block
expect:
- all:
  - [beside, block_1, block_2]
