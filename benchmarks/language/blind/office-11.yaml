id: office-11
scene: scenes/home_office.yaml
category: relation-ref
instruction: "stand the water bottle between the two mugs"
expect:
  - all: [[between, water_bottle, mug_1, mug_2]]
tags: [between, count]
