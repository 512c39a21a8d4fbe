id: phys-container-14
category: container
tags: [container-in-container, mug, basket]
scene: scenes/pantry_counter.yaml
instruction: put both mugs in the basket
expect:
  - all: [["on", mug_red, basket], ["on", mug_green, basket]]
