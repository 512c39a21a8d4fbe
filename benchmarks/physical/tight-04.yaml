id: phys-tight-04
category: tight
tags: [cutlery, no-room, making-room]
scene: scenes/place_setting.yaml
instruction: lay the spoon between the knife and the fork
why: the 2 cm gap is narrower than the 4 cm spoon; the knife or the fork has to be slid apart first (either is fine), nothing else moves
may_move: [knife, fork]
expect:
  - all: [[between, spoon, knife, fork]]
