id: fresh-lemon-out
category: take-off
scene: scenes/pantry_shelf.yaml
instruction: take the lemon out of the bowl
tags: [fresh, take-off]
expect:
- all:
  - ['off', lemon, bowl]
