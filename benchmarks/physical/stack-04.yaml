id: phys-stack-04
category: stack
tags: [stated-order, mixed]
scene: scenes/blocks.yaml
instruction: build a tower of the big box, the big block and the small box
why: stated order, bottom first; the small box has to come off the middle box first
expect:
  - all: [["on", block_big, box_big], ["on", box_small, block_big]]
