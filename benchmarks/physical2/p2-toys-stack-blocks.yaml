id: p2-toys-stack-blocks
scene: scenes/toddler_toy_table.yaml
category: stack
instruction: "stack the blocks"
expect:
  - all: [["on", block_medium, block_big], ["on", block_small, block_medium]]
why: "no order given; sizes 8, 6 and 4 cm: the sensible tower is big, medium, small"
tags: ["unordered", "size-order"]
