id: kids-07
scene: scenes/kids_play_table.yaml
category: position-ref
instruction: "put the middle block on top of the big green one"
expect:
  - all: [["on", block_2, block_3]]
why: "blocks from left to right: red, blue, green -> the middle one is blue"
tags: [one-anaphora]
