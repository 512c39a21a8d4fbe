id: phys4-hardware-02
scene: scenes/hardware.yaml
instruction: put the hammer head in the blue bin
expect:
  - all: [['on', hammer_head, parts_bin]]
why: '1.2 kg of steel; 120 mm long, so it has to go in lengthwise (bin inside 142 x 92 mm)'
category: container
tags: [heavy, container]
