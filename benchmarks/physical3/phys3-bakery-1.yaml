id: phys3-bakery-1
scene: scenes/bakery_counter.yaml
instruction: put the cupcakes in the cake tin
expect:
- all:
  - ['on', cupcake_1, cake_tin]
  - ['on', cupcake_2, cake_tin]
  - ['on', cupcake_3, cake_tin]
why: three 6 cm cupcakes packed into a 20 cm round tin
category: pack
tags: [round-in-round, several]
