id: phys4-hardware-01
scene: scenes/hardware.yaml
instruction: put the wood stain on the mat
expect:
  - all: [['on', stain_tin, counter_mat]]
why: '0.95 kg steel tin of wood stain, 100 mm across: close to the 110 mm opening'
category: support
tags: [heavy, near-limit, support]
