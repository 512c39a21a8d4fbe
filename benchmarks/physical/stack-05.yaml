id: phys-stack-05
category: stack
tags: [stated-order, occupied, making-room]
scene: scenes/blocks.yaml
instruction: put the blue block on the big box and the small block on the middle box
why: the small box covers most of the middle box's 8 cm top, so it has to be moved off before the small block fits there
may_move: [box_small]
expect:
  - all: [["on", block_blue, box_big], ["on", block_small, box_mid]]
