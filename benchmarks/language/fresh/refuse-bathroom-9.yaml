id: refuse-bathroom-9
category: refusal
tags: [refusal]
scene: ../scenes/bathroom.yaml
instruction: rotate the comb
why: no rotation relation
expect: []
expect_refusal: true
