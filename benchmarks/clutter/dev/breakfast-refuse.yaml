id: clutter-breakfast-refuse
category: refusal
tags: [no_room]
scene: ../scenes/breakfast.yaml
instruction: put the pear to the right of the milk carton
expect: []
expect_refusal: true
