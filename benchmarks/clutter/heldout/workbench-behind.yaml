id: clutter-workbench-behind
category: dense
scene: ../scenes/workbench.yaml
instruction: put the safety glasses behind the hammer
expect:
  - all: [[behind, glasses, hammer]]
