id: refuse-desk-5
category: refusal
tags: [refusal]
scene: ../scenes/desk.yaml
instruction: put the mug under the tray
why: no under relation
expect: []
expect_refusal: true
