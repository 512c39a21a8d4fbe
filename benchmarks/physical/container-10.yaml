id: phys-container-10
category: container
tags: [several-in-one, pot]
scene: scenes/pantry_counter.yaml
instruction: put the potatoes in the pot
why: two 9 x 6 cm potatoes fit side by side in a 16 cm saucepan (15.2 cm inside)
expect:
  - all: [["on", potato, pot]]
