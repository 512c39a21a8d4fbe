id: refuse-desk-1
category: refusal
tags: [refusal]
scene: ../scenes/desk.yaml
instruction: put the black one on the tray
why: phone and stapler are both black
expect: []
expect_refusal: true
