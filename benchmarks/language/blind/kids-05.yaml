id: kids-05
scene: scenes/kids_play_table.yaml
category: comparison
instruction: "the two smaller blocks go in the toy box"
expect:
  - all: [["on", block_1, toy_box], ["on", block_2, toy_box]]
why: "small red + medium blue; the big green stays"
tags: [count]
