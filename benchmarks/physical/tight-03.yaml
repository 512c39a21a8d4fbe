id: phys-tight-03
category: tight
tags: [cutlery, two-objects, support]
scene: scenes/place_setting.yaml
instruction: put the knife and the fork on the board
why: both go on a 28 x 18 cm board without touching each other; the fork sits 2 cm from the knife and 2.5 cm from the spoon
may_move: [spoon]
expect:
  - all: [["on", knife, board], ["on", fork, board]]
