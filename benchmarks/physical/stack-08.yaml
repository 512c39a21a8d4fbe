id: phys-stack-08
category: stack
tags: [stated-order, sequential]
scene: scenes/blocks.yaml
instruction: put the blue block on the big block, then put the small box on the blue block
expect:
  - all: [["on", block_blue, block_big]]
  - all: [["on", box_small, block_blue], ["on", block_blue, block_big]]
