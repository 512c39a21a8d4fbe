id: refuse-bathroom-3
category: refusal
tags: [refusal]
scene: ../scenes/bathroom.yaml
instruction: put the toothbrush 5 cm left of the bottle
why: distances are not SPEC relations
expect: []
expect_refusal: true
