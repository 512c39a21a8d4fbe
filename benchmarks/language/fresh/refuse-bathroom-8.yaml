id: refuse-bathroom-8
category: refusal
tags: [refusal]
scene: ../scenes/bathroom.yaml
instruction: put the bottle in the corner
why: no corner relation
expect: []
expect_refusal: true
