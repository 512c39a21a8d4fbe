id: refuse-bathroom-2
category: refusal
tags: [refusal]
scene: ../scenes/bathroom.yaml
instruction: put the soap under the tray
why: no under relation
expect: []
expect_refusal: true
