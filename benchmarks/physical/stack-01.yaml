id: phys-stack-01
category: stack
tags: [unordered, size-order]
scene: scenes/blocks.yaml
instruction: stack the blocks
why: no order is given; a sensible person puts the 8 cm block at the bottom, then the 6 cm, then the 4 cm
expect:
  - all: [["on", block_blue, block_big], ["on", block_small, block_blue]]
