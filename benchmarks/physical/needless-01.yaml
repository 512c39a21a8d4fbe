id: phys-needless-01
category: needless
tags: [already-holds]
scene: scenes/blocks.yaml
instruction: put the blue block near the big block
why: the blue block is already 4 cm from the big block; nothing needs to move
may_move: []
expect:
  - all: [[near, block_blue, block_big]]
