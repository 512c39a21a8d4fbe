id: refuse-bathroom-1
category: refusal
tags: [refusal]
scene: ../scenes/bathroom.yaml
instruction: put the cup on the tray
why: two cups
expect: []
expect_refusal: true
