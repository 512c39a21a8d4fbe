id: bar-14
scene: scenes/bar_counter.yaml
category: plain
instruction: "ok so guests are coming in 10 min, could you stand both cans and the beer next to the shaker?"
expect:
  - all: [[beside, soda_can, cocktail_shaker], [beside, tonic_can, cocktail_shaker], [beside, beer_bottle, cocktail_shaker]]
why: "\"the beer\" = the bottle; the silver can is already beside the shaker and may stay"
tags: [count, chatty]
