id: phys-container-04
category: container
tags: [refusal, does-not-fit]
scene: scenes/fruit_bowls.yaml
instruction: put the plate into the small bowl
expect_refusal: true
why: the 20 cm side plate cannot go into a 12 cm bowl (and is too wide and flat for the gripper anyway)
expect: []
