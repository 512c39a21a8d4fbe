id: refuse-bathroom-4
category: refusal
tags: [refusal]
scene: ../scenes/bathroom.yaml
instruction: swap the soap and the sponge
why: no swap relation
expect: []
expect_refusal: true
