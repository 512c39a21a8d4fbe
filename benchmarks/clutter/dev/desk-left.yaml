id: clutter-desk-left
category: dense
scene: ../scenes/desk.yaml
instruction: put the eraser to the left of the tape
expect:
  - all: [[left_of, eraser, tape]]
