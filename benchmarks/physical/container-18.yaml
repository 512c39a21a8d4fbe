id: phys-container-18
category: container
tags: [refusal, does-not-fit, pot, box]
scene: scenes/pantry_counter.yaml
instruction: put the pot in the square box
expect_refusal: true
why: a 16 cm saucepan does not fit into a 15 cm box (14 cm inside)
expect: []
