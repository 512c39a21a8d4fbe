id: phys-needless-05
category: needless
tags: [nearly-holds, least-motion]
scene: scenes/blocks.yaml
instruction: put the small block close to the blue block
why: the small block is 16.5 cm from the blue block, just outside "close"; a short slide of the small block is enough, nothing else moves
may_move: []
expect:
  - all: [[near, block_small, block_blue]]
