id: clutter-desk-near
category: dense
scene: ../scenes/desk.yaml
instruction: put the sticky notes near the eraser
expect:
  - all: [[near, sticky, eraser]]
