id: clutter-desk-refuse-tray
category: refusal
tags: [no_room, taken]
scene: ../scenes/desk.yaml
instruction: put the tape on the tray
expect: []
expect_refusal: true
