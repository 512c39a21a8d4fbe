id: phys3-bakery-7
scene: scenes/bakery_counter.yaml
instruction: put the cake tin on top of the cake box
expect:
- all:
  - ['on', cake_tin, cake_box]
why: 20 cm tin held by the rim, set on a closed box
category: container
tags: [rim, onto-box]
