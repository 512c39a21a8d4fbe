id: phys3-ramen-2
scene: scenes/ramen_counter.yaml
instruction: put the blue bowl in the black bowl
expect:
- all:
  - ['on', bowl_small, bowl_big]
category: container
tags: [round-in-round, rim]
