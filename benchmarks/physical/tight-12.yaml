id: phys-tight-12
category: tight
tags: [refusal, not-graspable, flat]
scene: scenes/desk_pens.yaml
instruction: move the notebook away from the phone
expect_refusal: true
why: "the A5 notebook is 21 x 14.8 cm, both sides wider than the RG2's 11 cm stroke, and it has no rim, so it cannot be grasped (its 12 mm thickness alone would not stop a grasp: see README)"
expect: []
