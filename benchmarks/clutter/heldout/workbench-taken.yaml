id: clutter-workbench-taken
category: make_room
tags: [taken]
scene: ../scenes/workbench.yaml
instruction: put the tape measure on the parts tray
may_move: [screws]
expect:
  - all: [["on", tape_measure, tray]]
