id: clutter-workbench-near
category: dense
scene: ../scenes/workbench.yaml
instruction: put the nut box close to the pliers
expect:
  - all: [[near, nuts, pliers]]
