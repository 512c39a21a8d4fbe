id: craft-13
scene: scenes/craft_table.yaml
category: sequence
instruction: "put the white paint pot on the cutting mat and then put the paintbrush next to it"
expect:
  - all: [["on", paint_pot_3, cutting_mat]]
  - all: [[beside, paintbrush, paint_pot_3]]
why: "\"it\" = the white pot"
tags: [pronoun, colour]
