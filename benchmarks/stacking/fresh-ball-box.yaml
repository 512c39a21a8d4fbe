id: fresh-ball-box
category: container
scene: scenes/toy_corner.yaml
instruction: drop the ball in the toy box
tags: [fresh, container]
expect:
- all:
  - ['on', ball, toy_box]
