id: phys3-bakery-10
scene: scenes/bakery_counter.yaml
instruction: put the bread basket on the cake box
expect:
- all:
  - ['on', bread_basket, cake_box]
why: 26 x 18 cm oval basket is held by its wall
category: container
tags: [rim, onto-box]
