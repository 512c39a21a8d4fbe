id: phys-container-11
category: container
tags: [box-in-box, square]
scene: scenes/pantry_counter.yaml
instruction: put the tea box in the square box
expect:
  - all: [["on", tea_box, box]]
