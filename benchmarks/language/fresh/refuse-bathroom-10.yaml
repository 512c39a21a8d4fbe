id: refuse-bathroom-10
category: refusal
tags: [refusal]
scene: ../scenes/bathroom.yaml
instruction: put the soap next to it
why: the pronoun refers to nothing
expect: []
expect_refusal: true
