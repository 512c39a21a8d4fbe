id: phys-container-13
category: container
tags: [refusal, does-not-fit, cup]
scene: scenes/pantry_counter.yaml
instruction: put the onion in the cup
expect_refusal: true
why: a 7.5 cm onion does not go into a 7.5 cm tea cup (6.9 cm inside)
expect: []
