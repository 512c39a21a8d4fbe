id: phys-stack-03
category: stack
tags: [unordered, supports, equal-size]
scene: scenes/blocks.yaml
instruction: stack the coasters
why: the three coasters are the same size, so any order is fine
expect:
  - any:
      - [["on", coaster_2, coaster_1], ["on", coaster_3, coaster_2]]
      - [["on", coaster_3, coaster_1], ["on", coaster_2, coaster_3]]
      - [["on", coaster_1, coaster_2], ["on", coaster_3, coaster_1]]
      - [["on", coaster_3, coaster_2], ["on", coaster_1, coaster_3]]
      - [["on", coaster_1, coaster_3], ["on", coaster_2, coaster_1]]
      - [["on", coaster_2, coaster_3], ["on", coaster_1, coaster_2]]
