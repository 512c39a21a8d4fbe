id: phys4-hardware-08
scene: scenes/hardware.yaml
instruction: 'put the tape measure on the mat, then put the hammer head on the tray'
expect:
  - all: [['on', tape_measure, counter_mat]]
  - all: [['on', hammer_head, parts_tray]]
category: sequence
tags: [sequential, heavy, support]
