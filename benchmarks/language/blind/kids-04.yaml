id: kids-04
scene: scenes/kids_play_table.yaml
category: colour
instruction: "put the red, blue and green blocks right next to each other"
expect:
  - all: [[together, block_1, block_2, block_3]]
why: "\"next to each other\" for a group = together"
