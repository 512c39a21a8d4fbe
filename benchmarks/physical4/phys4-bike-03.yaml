id: phys4-bike-03
scene: scenes/bike.yaml
instruction: put the bell in the cup
expect:
  - all: [['on', bike_bell, parts_cup]]
why: '55 mm bell in a 69 mm opening; chrome, friction 0.3'
category: container
tags: [container, slippery]
