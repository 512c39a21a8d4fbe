id: fresh-mixed
category: mixed
scene: scenes/toy_corner.yaml
instruction: put the toy car to the left of the toy box, then put the purple block
  on the orange block
tags: [fresh, sequential]
expect:
- all:
  - [left_of, toy_car, toy_box]
- all:
  - ['on', purple_block, orange_block]
