id: refuse-bathroom-5
category: refusal
tags: [refusal]
scene: ../scenes/bathroom.yaml
instruction: put the towel on the tray
why: no towel
expect: []
expect_refusal: true
