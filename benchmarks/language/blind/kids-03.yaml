id: kids-03
scene: scenes/kids_play_table.yaml
category: verb
instruction: "stack the blocks, biggest at the bottom"
expect:
  - all: [["on", block_2, block_3], ["on", block_1, block_2]]
why: "tower green (8 cm) <- blue (6 cm) <- red (4 cm)"
tags: [comparison, stack]
