id: phys-container-17
category: container
tags: [oval, several-in-one]
scene: scenes/pantry_counter.yaml
instruction: put the potatoes in the oval dish
why: the two potatoes must go end to end along the long axis of the 24 x 15 cm oval
expect:
  - all: [["on", potato, dish]]
