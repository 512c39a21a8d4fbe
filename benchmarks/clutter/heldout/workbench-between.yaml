id: clutter-workbench-between
category: dense
scene: ../scenes/workbench.yaml
instruction: put the pliers between the tape roll and the hammer
expect:
  - all: [[between, pliers, tape_roll, hammer]]
