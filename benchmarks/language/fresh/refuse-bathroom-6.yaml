id: refuse-bathroom-6
category: refusal
tags: [refusal]
scene: ../scenes/bathroom.yaml
instruction: put the sponge in the bottle
why: the bottle is not a support
expect: []
expect_refusal: true
