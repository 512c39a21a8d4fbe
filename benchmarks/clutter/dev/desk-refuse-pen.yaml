id: clutter-desk-refuse-pen
category: refusal
tags: [no_room, boxed_in]
scene: ../scenes/desk.yaml
instruction: put the pen next to the mug
expect: []
expect_refusal: true
