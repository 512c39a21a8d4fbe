id: refuse-desk-7
category: refusal
tags: [refusal]
scene: ../scenes/desk.yaml
instruction: put the laptop on the tray
why: no laptop
expect: []
expect_refusal: true
