id: phys-tight-11
category: tight
tags: [pens, far]
scene: scenes/desk_pens.yaml
instruction: move the blue pen far away from the phone
expect:
  - all: [[far_from, pen_blue, phone]]
