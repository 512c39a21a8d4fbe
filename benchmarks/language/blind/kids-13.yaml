id: kids-13
scene: scenes/kids_play_table.yaml
category: relation-ref
instruction: "the block closest to the duck goes in the toy box"
expect:
  - all: [["on", block_3, toy_box]]
why: "green block is ~18 cm from the duck, blue ~33, red ~59"
