id: phys-container-07
category: container
tags: [refusal, does-not-fit, several-in-one]
scene: scenes/fruit_bowls.yaml
instruction: put the pear and the lemon in the small bowl
expect_refusal: true
why: a 7 cm pear and a 7 x 5.5 cm lemon cannot lie side by side inside a 12 cm bowl (11.2 cm inside), and fruit cannot rest on fruit
expect: []
