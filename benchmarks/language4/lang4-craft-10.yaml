id: lang4-craft-10
scene: scenes/craft_table.yaml
instruction: "put the yellow cup inside the white one"
expect:
  - all: [["on", "cup_1", "cup_3"]]
why: "round in round: the 7 cm cup fits the 8.5 cm cup (inner 7.9 cm)"
category: stacking
tags: [nesting, colour, pronoun]
