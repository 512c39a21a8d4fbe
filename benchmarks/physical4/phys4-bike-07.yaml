id: phys4-bike-07
scene: scenes/bike.yaml
instruction: move the lube to the right of the water bottle
expect:
  - all: [[right_of, chain_lube, water_bottle]]
why: 'tall, narrow, oily bottle (friction 0.3) placed near the right edge'
category: move
tags: [slippery, move]
