id: phys4-hardware-03
scene: scenes/hardware.yaml
instruction: clear the tray
expect:
  - all: [['off', screw_box, parts_tray], ['off', tape_measure, parts_tray]]
category: clear
tags: [clear, support]
