id: phys-tight-10
category: tight
tags: [pens, together, label]
scene: scenes/desk_pens.yaml
instruction: move the pens behind the notebook and keep them together
why: three pens have to lie close together in the 10 cm strip behind the notebook
expect:
  - all: [[behind, pen, notebook], [together, pen_blue, pen_red, pen_black]]
