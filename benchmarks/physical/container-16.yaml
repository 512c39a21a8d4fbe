id: phys-container-16
category: container
tags: [move-container, rim-grasp, pot]
scene: scenes/pantry_counter.yaml
instruction: move the pot in front of the square box
why: the 16 cm saucepan is held by its rim; the free spot between the box and the oval dish is only about 20 cm deep
expect:
  - all: [[in_front_of, pot, box]]
