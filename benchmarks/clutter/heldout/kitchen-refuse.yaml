id: clutter-kitchen-refuse
category: refusal
tags: [no_room]
scene: ../scenes/kitchen.yaml
instruction: put the carrot in the small bowl
expect: []
expect_refusal: true
