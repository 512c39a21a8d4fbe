id: phys-container-09
category: container
tags: [tall-in-basket, several-in-one]
scene: scenes/pantry_counter.yaml
instruction: put the ketchup, the mustard and the tea box in the basket
expect:
  - all: [["on", ketchup, basket], ["on", mustard, basket], ["on", tea_box, basket]]
