id: clutter-workbench-boxed
category: make_room
tags: [boxed_in]
scene: ../scenes/workbench.yaml
instruction: put the screwdriver in front of the toolbox
may_move: [glue]
expect:
  - all: [[in_front_of, screwdriver, toolbox]]
