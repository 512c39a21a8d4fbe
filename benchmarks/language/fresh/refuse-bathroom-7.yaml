id: refuse-bathroom-7
category: refusal
tags: [refusal]
scene: ../scenes/bathroom.yaml
instruction: do not move the comb
why: negation
expect: []
expect_refusal: true
