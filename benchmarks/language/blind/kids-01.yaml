id: kids-01
scene: scenes/kids_play_table.yaml
category: plain
instruction: "put the teddy bear in the toy box"
expect:
  - all: [["on", teddy_bear, toy_box]]
tags: [multi-word]
