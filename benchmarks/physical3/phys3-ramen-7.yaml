id: phys3-ramen-7
scene: scenes/ramen_counter.yaml
instruction: put the tea cup in the white bowl
expect:
- all:
  - ['on', tea_cup, bowl_medium]
category: container
tags: [round-in-round]
