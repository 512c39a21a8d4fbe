id: phys3-ramen-1
scene: scenes/ramen_counter.yaml
instruction: stack the bowls
expect:
- all:
  - ['on', bowl_medium, bowl_big]
  - ['on', bowl_small, bowl_medium]
why: bowls stack by nesting; only small in medium in big fits
category: stack-free
tags: [no-order, nest, round-in-round]
