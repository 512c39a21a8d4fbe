id: phys-container-12
category: container
tags: [mug, small-thing]
scene: scenes/pantry_counter.yaml
instruction: put the egg in the red mug
expect:
  - all: [["on", egg, mug_red]]
