id: phys3-bakery-2
scene: scenes/bakery_counter.yaml
instruction: put the blue cookie tin into the bread basket
expect:
- all:
  - ['on', cookie_tin, bread_basket]
why: '12 cm tin is wider than the stroke: held by its wall; square corners must clear the oval basket'
category: container
tags: [rim, square-in-round]
