id: clutter-workbench-refuse
category: refusal
tags: [no_room]
scene: ../scenes/workbench.yaml
instruction: put the pliers behind the toolbox
expect: []
expect_refusal: true
