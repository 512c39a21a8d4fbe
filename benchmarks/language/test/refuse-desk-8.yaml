id: refuse-desk-8
category: refusal
tags: [refusal]
scene: ../scenes/desk.yaml
instruction: do not put the pen on the tray
why: negation
expect: []
expect_refusal: true
