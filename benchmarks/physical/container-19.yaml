id: phys-container-19
category: container
tags: [refusal, does-not-fit, pens, tight]
scene: scenes/desk_pens.yaml
instruction: put the red pen in the pencil cup
expect_refusal: true
why: the robot only grasps from above and cannot stand a pen upright; lying flat, a 14.5 cm pen does not fit into an 8 cm cup
expect: []
