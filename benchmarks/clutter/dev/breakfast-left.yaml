id: clutter-breakfast-left
category: dense
scene: ../scenes/breakfast.yaml
instruction: put the orange to the left of the spoon
expect:
  - all: [[left_of, orange, spoon]]
