id: phys-tight-08
category: tight
tags: [pens, boxed-in]
scene: scenes/desk_pens.yaml
instruction: move the red pen to the right of the notebook
why: the red pen lies 2 cm from the blue pen and 2 cm from the black pen; moving one of them aside first is acceptable
may_move: [pen_blue, pen_black]
expect:
  - all: [[right_of, pen_red, notebook]]
