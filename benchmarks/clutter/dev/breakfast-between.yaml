id: clutter-breakfast-between
category: dense
scene: ../scenes/breakfast.yaml
instruction: put the salt shaker between the orange and the pear
may_move: []
expect:
  - all: [[between, salt, orange, pear]]
