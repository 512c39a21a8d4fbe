id: kids-15
scene: scenes/kids_play_table.yaml
category: sequence
instruction: "put the teddy in the toy box, then the duck, then the car"
expect:
  - all: [["on", teddy_bear, toy_box]]
  - all: [["on", rubber_duck, toy_box]]
  - all: [["on", toy_car, toy_box]]
why: "elliptic clauses: each \"then X\" reuses \"put ... in the toy box\"; three steps"
tags: [ellipsis]
