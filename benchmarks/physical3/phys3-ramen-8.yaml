id: phys3-ramen-8
scene: scenes/ramen_counter.yaml
instruction: put the black bowl on top of the napkin box
expect:
- all:
  - ['on', bowl_big, napkin_box]
why: 18 cm bowl held by its rim, set on a closed box that itself cannot be picked
category: container
tags: [rim, onto-box]
