id: craft-09
scene: scenes/craft_table.yaml
category: position-ref
instruction: "put the paint pot at the back on the cutting mat"
expect:
  - all: [["on", paint_pot_3, cutting_mat]]
why: "white pot (y -0.12) sits behind the red and green ones (y -0.20)"
