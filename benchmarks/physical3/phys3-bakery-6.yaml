id: phys3-bakery-6
scene: scenes/bakery_counter.yaml
instruction: take the roll off the paper bag and put it in the bread basket
expect:
- all:
  - ['off', roll_1, paper_bag]
  - ['on', roll_1, bread_basket]
category: flat
tags: ['off']
