id: phys3-bakery-4
scene: scenes/bakery_counter.yaml
instruction: put the roll that is next to the cookie tin onto the paper bag
expect:
- all:
  - ['on', roll_2, paper_bag]
why: the paper bag already holds the other roll; there is room beside it, nothing has to move
category: flat
tags: [onto-thin, tight-place]
