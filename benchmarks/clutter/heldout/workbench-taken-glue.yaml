id: clutter-workbench-taken-glue
category: make_room
tags: [taken]
scene: ../scenes/workbench.yaml
instruction: put the glue bottle on the parts tray
may_move: [screws]
expect:
  - all: [["on", glue, tray]]
