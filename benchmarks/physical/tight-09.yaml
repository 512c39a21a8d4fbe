id: phys-tight-09
category: tight
tags: [pens, support]
scene: scenes/desk_pens.yaml
instruction: put the black pen on the notebook
expect:
  - all: [["on", pen_black, notebook]]
