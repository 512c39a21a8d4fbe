id: phys-container-08
category: container
tags: [tall-in-basket, standing]
scene: scenes/pantry_counter.yaml
instruction: stand the ketchup bottle in the basket
why: a 20 cm bottle stands in a 10 cm deep basket, held by its walls
expect:
  - all: [["on", ketchup, basket]]
