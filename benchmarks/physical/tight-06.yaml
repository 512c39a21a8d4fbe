id: phys-tight-06
category: tight
tags: [cutlery, boxed-in]
scene: scenes/place_setting.yaml
instruction: move the fork next to the glass
why: the fork lies between the knife and the spoon (2.0 and 2.5 cm); moving a neighbour aside first is acceptable
may_move: [knife, spoon]
expect:
  - all: [[beside, fork, glass]]
