id: phys4-hardware-06
scene: scenes/hardware.yaml
instruction: put the granite sample on the tray
expect:
  - all: [['on', granite_sample, parts_tray]]
why: 'polished stone, friction 0.2, 0.54 kg: holds (about 27 N of friction for 5.3 N) but can slip'
category: support
tags: [slippery, support]
