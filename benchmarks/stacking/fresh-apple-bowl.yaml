id: fresh-apple-bowl
category: container
scene: scenes/pantry_shelf.yaml
instruction: place the apple in the bowl
tags: [fresh, container]
expect:
- all:
  - ['on', apple, bowl]
may_move: [lemon]
