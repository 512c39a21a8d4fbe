id: lang4-sewing-11
scene: scenes/sewing_table.yaml
instruction: "put the wool from the tin onto the blue fabric, then put the thimble where it was"
expect:
  - all: [["on", "wool", "fabric_2"]]
  - all: [["on", "thimble", "button_tin"]]
why: "\"where it was\" is the tin the wool came out of"
category: sequence
tags: [sequence, anaphora, colour]
