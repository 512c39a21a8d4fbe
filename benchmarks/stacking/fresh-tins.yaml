id: fresh-tins
category: tower
scene: scenes/pantry_shelf.yaml
instruction: stack the yellow tin on the red tin
tags: [fresh, tower-2]
expect:
- all:
  - ['on', yellow_tin, red_tin]
