id: phys4-hardware-07
scene: scenes/hardware.yaml
instruction: 'make a tower on the granite sample: the box of screws on it and the tape measure on top'
expect:
  - all: [['on', screw_box, granite_sample], ['on', tape_measure, screw_box]]
why: ordered stack on a slippery polished base
category: stack
tags: [stack, ordered, slippery]
