id: phys-stack-02
category: stack
tags: [unordered, size-order, already-stacked]
scene: scenes/blocks.yaml
instruction: make a tower with the three boxes
why: biggest at the bottom; the small box already sits on the middle box, which itself has to go onto the big box
expect:
  - all: [["on", box_mid, box_big], ["on", box_small, box_mid]]
