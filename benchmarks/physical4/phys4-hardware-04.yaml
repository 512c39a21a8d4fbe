id: phys4-hardware-04
scene: scenes/hardware.yaml
instruction: put the box of nails into the blue bin
expect:
  - all: [['on', nail_box, parts_bin]]
why: '1 kg box with the box of wall plugs 6 mm to its right: only a front-to-back grasp is free'
category: container
tags: [heavy, tight, container]
